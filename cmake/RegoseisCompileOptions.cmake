# Compile flags shared by every regoseis target, through the interface target
# regoseis_options: warnings everywhere, fast code in Release, sanitizers on request.

add_library(regoseis_options INTERFACE)
target_compile_options(regoseis_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion
  # GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# -O3 with -march=native: CI and users build where they run. -fno-math-errno lets
# sqrt inline and -fno-trapping-math lets the contact loop compute both sides of a
# selection in vector lanes (we never enable floating-point traps); IEEE
# semantics otherwise (no -ffast-math) so that NaN checks and bit-reproducibility
# hold. Measured on the reference column: +8% single thread (bench).
# The optimisation level is CMake's per build type (Release: -O3 -DNDEBUG) and
# is not set here: a CMAKE_CXX_FLAGS_<CONFIG> set in this file would override a
# build directory's own, such as tools/test.sh's sanitizer build ("-O1 -g1",
# asserts on).
target_compile_options(regoseis_options INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-fno-math-errno -fno-trapping-math>)
# No FMA contraction: a vectorised loop and its scalar remainder must round the
# same way, or the split of a loop between threads (which moves elements from
# one to the other) would change results. With it, 1 and 2 threads agree bit for
# bit (tests/dem_core/determinism_test.cpp); without, they part at 1e-16.
target_compile_options(regoseis_options INTERFACE -ffp-contract=off)
if(REGOSEIS_NATIVE)
  target_compile_options(regoseis_options INTERFACE -march=native)
endif()

if(REGOSEIS_SANITIZE)
  target_compile_options(regoseis_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(regoseis_options INTERFACE -fsanitize=address,undefined)
endif()

# Unity builds for the targets whose files share heavy headers (the command
# line: CLI11, header-only; the tests: gtest, toml++, HDF5): fewer, larger
# translation units, a shorter build. The libraries, the simulation's code
# among them, keep one object per file, so their optimised code does not
# depend on this. A build directory with CMAKE_UNITY_BUILD=ON (tools/test.sh's
# sanitizer build) batches every target. Helpers in anonymous namespaces must
# therefore have names unique within their target.
#   regoseis_unity_build(<target> [BATCH <files per unit, default 4; 0: all>])
function(regoseis_unity_build target)
  cmake_parse_arguments(U "" "BATCH" "" ${ARGN})
  if(NOT DEFINED U_BATCH)
    set(U_BATCH 4)
  endif()
  set_target_properties(${target} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE ${U_BATCH})
endfunction()
