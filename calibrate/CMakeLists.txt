# The laws: result types only. mission/ links this and nothing else of calibrate/.
add_library(regoseis_laws STATIC laws/laws.cpp laws/law_file.cpp)
target_link_libraries(regoseis_laws PUBLIC regoseis_common PRIVATE regoseis_io regoseis_hdf5)
