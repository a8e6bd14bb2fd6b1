# io/ and common/ behaviour the input and output paths rely on.
regoseis_test(io_toml_reader_test SOURCES toml_reader_test.cpp LIBS regoseis_io)
regoseis_test(io_atomic_file_test SOURCES atomic_file_test.cpp LIBS regoseis_io)
