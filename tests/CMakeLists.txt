# Tests by module; each executable is registered with ctest per test case.
include(GoogleTest)

# regoseis_test(<name> SOURCES ... LIBS ...)
function(regoseis_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main regoseis_options)
  target_compile_definitions(${name} PRIVATE
    REGOSEIS_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    REGOSEIS_BINARY="$<TARGET_FILE:regoseis>")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

foreach(dir architecture io dem_core column calibrate mission)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
