# mission: propagation, thresholds, scenarios, the law file and the two commands
# (one executable: the law-file and command tests run the binary).
regoseis_test(mission_tests
  SOURCES propagation_test.cpp thresholds_test.cpp scenario_test.cpp laws_group_test.cpp cli_test.cpp
    source_model_test.cpp formatted_numbers_test.cpp physical_ranges_test.cpp hostile_text_test.cpp size_limits_test.cpp
  LIBS regoseis_mission)
add_dependencies(mission_tests regoseis)
