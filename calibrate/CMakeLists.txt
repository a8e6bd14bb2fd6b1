# The laws: result types only. mission/ links this and nothing else of calibrate/.
add_library(regoseis_laws STATIC laws/laws.cpp laws/laws_group.cpp)
target_link_libraries(regoseis_laws PUBLIC regoseis_common PRIVATE regoseis_io regoseis_hdf5)

# The fits: case results -> fitted laws with uncertainties, the /fits group and the report.
add_library(regoseis_fits STATIC linear_fit.cpp case_fits.cpp gates.cpp speed_fits.cpp fits.cpp laws_from_fits.cpp
  report.cpp fits_group.cpp)
target_link_libraries(regoseis_fits PUBLIC regoseis_laws regoseis_io regoseis_common
  PRIVATE Eigen3::Eigen)

# calibrate: sweeps of column runs (the store of finished cases, MPI ranks) and
# the calibration file. Drives column/ and dem_core/.
add_library(regoseis_calibrate STATIC sweep.cpp case_store.cpp sweep_runner.cpp calibration_file.cpp
  parallel_run.cpp)
target_link_libraries(regoseis_calibrate PUBLIC regoseis_fits regoseis_column regoseis_io regoseis_common)
if(REGOSEIS_HAVE_MPI)
  target_link_libraries(regoseis_calibrate PRIVATE MPI::MPI_CXX)
  target_compile_definitions(regoseis_calibrate PRIVATE REGOSEIS_HAVE_MPI)
endif()
