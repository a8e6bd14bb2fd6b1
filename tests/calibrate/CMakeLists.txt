# calibrate: the fits on synthetic sweeps, the /fits file, the report and the plot script.
regoseis_test(calibrate_fits_test SOURCES fits_test.cpp LIBS regoseis_fits)
regoseis_test(calibrate_report_test SOURCES report_test.cpp LIBS regoseis_fits)
