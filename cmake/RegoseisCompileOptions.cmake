# Compile flags shared by every regoseis target, through the interface target
# regoseis_options: warnings everywhere, fast code in Release, sanitizers on request.

add_library(regoseis_options INTERFACE)
target_compile_options(regoseis_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion
  # GCC 12 reports false -Wrestrict positives inside std::string (GCC bug 105329).
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict>)

# -O3 with -march=native: CI and users build where they run. -fno-math-errno lets
# sqrt inline; we keep IEEE semantics otherwise (no -ffast-math) so that NaN checks
# and bit-reproducibility hold.
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O2 -g -DNDEBUG")
target_compile_options(regoseis_options INTERFACE $<$<CONFIG:Release,RelWithDebInfo>:-fno-math-errno>)
if(REGOSEIS_NATIVE)
  target_compile_options(regoseis_options INTERFACE -march=native)
endif()

if(REGOSEIS_SANITIZE)
  target_compile_options(regoseis_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(regoseis_options INTERFACE -fsanitize=address,undefined)
endif()
