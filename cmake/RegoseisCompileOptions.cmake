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
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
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
