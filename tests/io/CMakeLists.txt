# io/ and common/ behaviour the input and output paths rely on.
regoseis_test(io_toml_reader_test SOURCES toml_reader_test.cpp LIBS regoseis_io)
regoseis_test(io_atomic_file_test SOURCES atomic_file_test.cpp LIBS regoseis_io)
# Hostile values through the scene, sweep and scenario parsers (quick, parser-only).
regoseis_test(io_adversarial_values_test SOURCES adversarial_values_test.cpp
  LIBS regoseis_column regoseis_calibrate regoseis_mission)
# HDF5 files: killed writers, truncated and foreign files, layout versions.
regoseis_test(io_hdf5_file_test SOURCES hdf5_file_test.cpp LIBS regoseis_io)
# Outputs that cannot be written: a full disk (RLIMIT_FSIZE in a child) and a
# read-only folder (a child that runs as nobody under root), through the library
# and once through `regoseis simulate`.
regoseis_test(io_full_disk_test SOURCES full_disk_test.cpp LIBS regoseis_io)
add_dependencies(io_full_disk_test regoseis)
