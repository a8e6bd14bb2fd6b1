# study: studies of the simulation itself (accuracy against cost), driving column/.
add_library(regoseis_study STATIC accuracy_study.cpp accuracy_output.cpp)
target_link_libraries(regoseis_study PUBLIC regoseis_column regoseis_io regoseis_common)
