# The laws: result types only. mission/ links this and nothing else of calibrate/.
add_library(regoseis_laws STATIC laws/laws.cpp laws/law_file.cpp)
target_link_libraries(regoseis_laws PUBLIC regoseis_common PRIVATE regoseis_io regoseis_hdf5)

# The fits: case results -> fitted laws with uncertainties, the /fits group and the report.
add_library(regoseis_fits STATIC fits.cpp report.cpp fit_file.cpp)
target_link_libraries(regoseis_fits PUBLIC regoseis_laws regoseis_io regoseis_common
  PRIVATE Eigen3::Eigen)
