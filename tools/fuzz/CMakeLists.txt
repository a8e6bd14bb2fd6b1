# Fuzzing the input parsers (scene, sweep and mission scenario files): the
# harness, a standalone driver that GCC can build, a libFuzzer binary when the
# compiler is clang, and a bounded smoke run as a ctest (docs/reliability.md).
find_package(Threads REQUIRED)

add_library(regoseis_fuzz_harness STATIC parser_harness.cpp)
target_link_libraries(regoseis_fuzz_harness PUBLIC regoseis_calibrate regoseis_mission regoseis_options)
target_compile_definitions(regoseis_fuzz_harness PRIVATE REGOSEIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The driver's main() replays the corpus and mutates it; never linked with
# -fsanitize=fuzzer, which brings its own main().
add_executable(regoseis_fuzz_parsers standalone_driver.cpp)
target_link_libraries(regoseis_fuzz_parsers PRIVATE regoseis_fuzz_harness regoseis_options Threads::Threads)

# The seed corpus is the shipped files, read where they are, and the inputs
# that once broke a parser (regressions/).
set(REGOSEIS_FUZZ_CORPUS
  ${PROJECT_SOURCE_DIR}/scenarios/column
  ${PROJECT_SOURCE_DIR}/scenarios/calibration
  ${PROJECT_SOURCE_DIR}/scenarios/mission
  ${CMAKE_CURRENT_SOURCE_DIR}/regressions)

# Bounded: 3000 mutants of a fixed seed, a few seconds optimised and well under
# a minute under ASan + UBSan (tools/test.sh runs it there too: not labelled long).
add_test(NAME Fuzz.SmokeRunOfParsersSurvivesMutatedShippedFiles
  COMMAND regoseis_fuzz_parsers --runs 3000 --seed 1 --timeout-s 20
          --findings ${CMAKE_CURRENT_BINARY_DIR}/findings ${REGOSEIS_FUZZ_CORPUS})
set_tests_properties(Fuzz.SmokeRunOfParsersSurvivesMutatedShippedFiles PROPERTIES TIMEOUT 120 LABELS fuzz)
add_dependencies(quick_tests regoseis_fuzz_parsers)

# With clang, a coverage-guided libFuzzer binary as well. For guidance inside the
# parsers, configure the whole build with -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  option(REGOSEIS_LIBFUZZER "Build the libFuzzer binary regoseis_libfuzzer_parsers (clang)" ON)
  if(REGOSEIS_LIBFUZZER)
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address")
    set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer,address")
    check_cxx_source_compiles(
      "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }"
      REGOSEIS_HAVE_LIBFUZZER)
    unset(CMAKE_REQUIRED_FLAGS)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    if(REGOSEIS_HAVE_LIBFUZZER)
      add_executable(regoseis_libfuzzer_parsers parser_harness.cpp)
      target_link_libraries(regoseis_libfuzzer_parsers PRIVATE regoseis_calibrate regoseis_mission regoseis_options)
      target_compile_definitions(regoseis_libfuzzer_parsers PRIVATE REGOSEIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      target_compile_options(regoseis_libfuzzer_parsers PRIVATE -fsanitize=fuzzer,address,undefined)
      target_link_options(regoseis_libfuzzer_parsers PRIVATE -fsanitize=fuzzer,address,undefined)
    else()
      message(STATUS "regoseis: this clang cannot link -fsanitize=fuzzer; no libFuzzer binary")
    endif()
  endif()
endif()
