# column: the seismic column experiment (docs/method.md §2) on top of dem_core.
add_library(regoseis_column STATIC lammps_data.cpp scene.cpp scene_reader.cpp
  initial_column.cpp packing_report.cpp phase_runner.cpp dissipation.cpp protocol.cpp
  phases/settle.cpp phases/decompress.cpp phases/relax.cpp phases/wait.cpp phases/wave.cpp
  observables.cpp experiment.cpp run_summary.cpp
  state_group.cpp packing_cache.cpp run_writer.cpp snapshots.cpp checkpoint_file.cpp)
target_link_libraries(regoseis_column PUBLIC regoseis_dem regoseis_io)
