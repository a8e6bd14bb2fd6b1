# dem_core: the soft-sphere DEM. Knows no files, fits or missions; OpenMP inside.
add_library(regoseis_dem STATIC
  material.cpp contact_model.cpp box.cpp particles.cpp packing.cpp
  laws/restitution_damping.cpp
  neighbor_list.cpp contact_history.cpp contact_kernel.cpp
  timestep.cpp pair_geometry.cpp staggered_allocator.cpp simulation.cpp
  probes/slice_energy.cpp probes/stress.cpp probes/energy.cpp probes/packing.cpp)
target_link_libraries(regoseis_dem PUBLIC regoseis_common Eigen3::Eigen OpenMP::OpenMP_CXX)
# The pair loop's loads through the grains' indices are written as whole rows
# of the grains' records transposed in registers; the vectoriser would make
# slower gathers of them (dem_core/pair_geometry.hpp).
set_source_files_properties(pair_geometry.cpp PROPERTIES COMPILE_OPTIONS
  $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-tree-vectorize>)
