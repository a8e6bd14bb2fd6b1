# calibrate: the fits on synthetic sweeps, the /fits file, the report and the plot script.
regoseis_test(calibrate_fits_tests SOURCES fits_test.cpp gates_test.cpp report_test.cpp LIBS regoseis_fits)
# The shipped calibration: made by a clean commit whose dem_core/ and column/
# are HEAD's, its fitted cases gated, its laws what a refit gives (reads git).
regoseis_test(calibrate_shipped_test SOURCES shipped_calibration_test.cpp LIBS regoseis_calibrate)
# The sweep: files, a tiny sweep end to end (resume, refit), and mpirun -np 2.
# Labelled long: column runs, and OpenMPI's own allocations would fail the
# leak checker of the sanitizer build.
regoseis_test(calibrate_sweep_test SOURCES sweep_test.cpp LIBS regoseis_calibrate LABELS long)
add_dependencies(calibrate_sweep_test regoseis)
# The gate sweep: a fresh calibration of small columns whose every case passes
# every physical gate (about a minute on one core). Labelled long: it is column
# runs, which the sanitizer build leaves out; the release build runs it.
regoseis_test(calibrate_gate_sweep_test SOURCES gate_sweep_test.cpp LIBS regoseis_calibrate LABELS long)
add_dependencies(calibrate_gate_sweep_test regoseis)
# Load test: 200 tiny cases under mpirun -np 2, one rank killed with SIGKILL,
# --resume, the result compared with a serial run's (the comparison tool reads
# two calibration files). Labelled long; skipped (77) without mpirun.
add_executable(calibrate_compare_calibrations compare_calibrations.cpp)
target_link_libraries(calibrate_compare_calibrations PRIVATE regoseis_calibrate regoseis_options)
add_test(NAME LoadTest.TwoHundredCasesUnderMpirunSurviveAKilledRankAndResumeToTheSerialResult
  COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/mpi_kill_load_test.sh $<TARGET_FILE:regoseis>
          $<TARGET_FILE:calibrate_compare_calibrations> ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties(LoadTest.TwoHundredCasesUnderMpirunSurviveAKilledRankAndResumeToTheSerialResult
  PROPERTIES LABELS long TIMEOUT 900 SKIP_RETURN_CODE 77
  COST 1000)  # the longest test: started first, so that it does not run alone at the end
