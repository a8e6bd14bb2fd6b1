# study: the accuracy study's file, its knobs, and a tiny study end to end
# (library and command line). The end-to-end tests settle columns: labelled long.
regoseis_test(study_file_test SOURCES accuracy_output_test.cpp LIBS regoseis_study)
target_include_directories(study_file_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
# Each of its tests runs the tiny study on packings cached in the build tree: one
# at a time, so that the first settles them and the others reuse them (run side
# by side, two of them settled the same packings, 35 s each).
regoseis_test(study_run_test SOURCES accuracy_run_test.cpp LIBS regoseis_study LABELS long
  PROPERTIES RESOURCE_LOCK study_packings)
target_include_directories(study_run_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(study_run_test PRIVATE REGOSEIS_STUDY_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/packings")
add_dependencies(study_run_test regoseis)
