# Google Benchmark microbenchmarks: build/release/bench/regoseis_microbench (the
# step's phases on the reference column, and the roofline's ceilings).
add_executable(regoseis_microbench microbenchmarks.cpp roofline.cpp)
target_link_libraries(regoseis_microbench PRIVATE regoseis_validation benchmark::benchmark regoseis_options)
