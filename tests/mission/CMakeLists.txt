# mission: propagation, thresholds, scenarios, the law file and the two commands.
regoseis_test(mission_propagation_test SOURCES propagation_test.cpp LIBS regoseis_mission)
regoseis_test(mission_thresholds_test SOURCES thresholds_test.cpp LIBS regoseis_mission)
regoseis_test(mission_scenario_test SOURCES scenario_test.cpp LIBS regoseis_mission)
regoseis_test(mission_law_file_test SOURCES law_file_test.cpp LIBS regoseis_mission)
add_dependencies(mission_law_file_test regoseis)  # runs the binary on a damaged file
regoseis_test(mission_cli_test SOURCES cli_test.cpp LIBS regoseis_mission)
add_dependencies(mission_cli_test regoseis)
