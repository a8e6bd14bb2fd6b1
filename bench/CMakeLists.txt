# Google Benchmark microbenchmarks: build/release/bench/regoseis_microbench.
add_executable(regoseis_microbench microbenchmarks.cpp)
target_link_libraries(regoseis_microbench PRIVATE regoseis_validation benchmark::benchmark regoseis_options)
