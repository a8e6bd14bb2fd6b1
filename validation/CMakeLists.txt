# validation: named scenes with closed-form answers, on top of dem_core.
add_library(regoseis_validation STATIC collisions.cpp chain.cpp reference_column.cpp)
target_link_libraries(regoseis_validation PUBLIC regoseis_dem)
