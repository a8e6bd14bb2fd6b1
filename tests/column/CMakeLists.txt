add_executable(column_tests protocol_test.cpp cache_test.cpp scene_file_test.cpp checkpoint_test.cpp hard_cases_test.cpp
  file_packing_test.cpp rest_attempts_test.cpp)
regoseis_unity_build(column_tests)  # as regoseis_test does: unique helper names within the target
target_link_libraries(column_tests PRIVATE regoseis_column GTest::gtest GTest::gtest_main regoseis_options)
target_include_directories(column_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set(column_test_cache ${CMAKE_CURRENT_BINARY_DIR}/packings)
target_compile_definitions(column_tests PRIVATE
  REGOSEIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  REGOSEIS_BINARY="$<TARGET_FILE:regoseis>"
  REGOSEIS_TEST_CACHE_DIR="${column_test_cache}")
add_dependencies(column_tests regoseis)
# Settled test columns are shared between the tests' processes through a cache
# that starts empty for every ctest run.
add_test(NAME ColumnTestCache.Clear COMMAND ${CMAKE_COMMAND} -E rm -rf ${column_test_cache})
set_tests_properties(ColumnTestCache.Clear PROPERTIES FIXTURES_SETUP column_cache)
gtest_discover_tests(column_tests DISCOVERY_TIMEOUT 60
  PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED column_cache LABELS long COST 10)  # COST: see regoseis_test
