# Google Benchmark microbenchmarks: build/release/bench/regoseis_microbench (the
# step's phases on the reference column, and the roofline's ceilings).
add_executable(regoseis_microbench microbenchmarks.cpp roofline.cpp)
target_link_libraries(regoseis_microbench PRIVATE regoseis_validation benchmark::benchmark regoseis_options)
# The SIMD decision's experiment (docs/performance.md, "Explicit vectors"):
# the pair phase in xsimd's explicit batches against the library's loop.
find_package(xsimd QUIET)
if(xsimd_FOUND)
  add_executable(regoseis_simd_experiment simd_pair_experiment.cpp)
  # Headers only: Debian's xsimd target also asks for xtl, which it does not need here.
  target_include_directories(regoseis_simd_experiment SYSTEM PRIVATE
    $<TARGET_PROPERTY:xsimd,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(regoseis_simd_experiment PRIVATE regoseis_validation benchmark::benchmark regoseis_options)
  # GCC 12 warns inside its own AVX-512 square root (avx512fintrin.h's
  # _mm512_undefined_pd, "may be used uninitialized"), a false positive that
  # xsimd's sqrt inlines here.
  target_compile_options(regoseis_simd_experiment PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
