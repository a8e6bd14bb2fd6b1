# calibrate: the fits on synthetic sweeps, the /fits file, the report and the plot script.
regoseis_test(calibrate_fits_test SOURCES fits_test.cpp LIBS regoseis_fits)
regoseis_test(calibrate_report_test SOURCES report_test.cpp LIBS regoseis_fits)
# The sweep: files, a tiny sweep end to end (resume, refit), and mpirun -np 2.
# Labelled long: column runs, and OpenMPI's own allocations would fail the
# leak checker of the sanitizer build.
regoseis_test(calibrate_sweep_test SOURCES sweep_test.cpp LIBS regoseis_calibrate LABELS long)
add_dependencies(calibrate_sweep_test regoseis)
