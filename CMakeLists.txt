# regoseis: seismic waves in rubble-pile asteroids, from granular dynamics to mission tables.
cmake_minimum_required(VERSION 3.22)
project(regoseis VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(REGOSEIS_NATIVE "Tune for the building machine (-march=native); CI builds and runs on one machine" ON)
option(REGOSEIS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(REGOSEIS_BUILD_TESTS "Build the GoogleTest suite" ON)
option(REGOSEIS_BUILD_BENCH "Build the Google Benchmark microbenchmarks" ON)
option(REGOSEIS_BUILD_FUZZ "Build the parsers' fuzz driver (tools/fuzz) with the tests" ON)
option(REGOSEIS_WITH_MPI "Spread calibration sweeps over MPI ranks when OpenMPI is found" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(RegoseisDependencies)
include(RegoseisCompileOptions)
include(RegoseisProvenance)

# Layers, bottom to top. Each module links only the ones below it; the
# architecture test (tests/architecture) checks the #include graph agrees.
add_subdirectory(common)      # errors, provenance, JSON writer: no physics
add_subdirectory(io)          # TOML reading with source positions, atomic files, HDF5 helpers
add_subdirectory(dem_core)    # soft-sphere DEM: knows no files, fits or missions
add_subdirectory(validation)  # named scenes with closed-form answers (collisions, chains)
add_subdirectory(column)      # the seismic column experiment built on dem_core
add_subdirectory(calibrate)   # sweeps of column runs -> laws (calibrate/laws is the result types)
add_subdirectory(study)       # accuracy against cost: knob studies of column runs
add_subdirectory(mission)     # applies laws to mission events; never sees the DEM
add_subdirectory(cli)         # the one executable

if(REGOSEIS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(REGOSEIS_BUILD_FUZZ)
    add_subdirectory(tools/fuzz)  # the parsers' fuzz driver and its bounded smoke test
  endif()
endif()
if(REGOSEIS_BUILD_BENCH)
  add_subdirectory(bench)
endif()
