# Settled test columns are shared between the tests' processes through a cache
# that starts empty for every ctest run.
set(column_test_cache ${CMAKE_CURRENT_BINARY_DIR}/packings)
add_test(NAME ColumnTestCache.Clear COMMAND ${CMAKE_COMMAND} -E rm -rf ${column_test_cache})
set_tests_properties(ColumnTestCache.Clear PROPERTIES FIXTURES_SETUP column_cache)
regoseis_test(column_tests
  SOURCES protocol_test.cpp cache_test.cpp snapshots_test.cpp checkpoint_test.cpp hard_cases_test.cpp
          file_packing_test.cpp rest_attempts_test.cpp
  LIBS regoseis_column LABELS long
  PROPERTIES TIMEOUT 900 FIXTURES_REQUIRED column_cache)
target_include_directories(column_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(column_tests PRIVATE REGOSEIS_TEST_CACHE_DIR="${column_test_cache}")
add_dependencies(column_tests regoseis)

# Quick column tests (no settling): the scene parser and the packing cache's
# key. Run by both builds of tools/test.sh.
regoseis_test(column_quick_tests SOURCES packing_key_test.cpp scene_reader_test.cpp LIBS regoseis_column)
add_dependencies(column_quick_tests regoseis)
target_compile_definitions(column_quick_tests PRIVATE REGOSEIS_CMAKE="${CMAKE_COMMAND}")
