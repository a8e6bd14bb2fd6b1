# study: the accuracy study's file, its knobs, and a tiny study end to end
# (library and command line). The end-to-end tests settle columns: labelled long.
regoseis_test(study_file_test SOURCES accuracy_file_test.cpp LIBS regoseis_study)
target_include_directories(study_file_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
regoseis_test(study_run_test SOURCES accuracy_run_test.cpp LIBS regoseis_study LABELS long)
target_include_directories(study_run_test PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(study_run_test PRIVATE REGOSEIS_STUDY_CACHE_DIR="${CMAKE_CURRENT_BINARY_DIR}/packings")
add_dependencies(study_run_test regoseis)
