regoseis_test(dem_core_tests
  SOURCES hertz_collision_test.cpp energy_ledger_test.cpp chain_wave_test.cpp conservation_test.cpp neighbor_list_test.cpp friction_test.cpp piston_test.cpp background_drag_test.cpp friction_mobilisation_test.cpp determinism_test.cpp validation_test.cpp cohesion_test.cpp hard_cases_test.cpp history_hard_cases_test.cpp restart_test.cpp
    contact_laws_test.cpp force_loop_laws_test.cpp
  LIBS regoseis_dem regoseis_validation)
target_include_directories(dem_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The 1e5-step energy drift of a random packing: labelled long (70 s under the
# sanitizers, which run the same code in the shorter tests above).
regoseis_test(dem_core_long_tests SOURCES elastic_packing_test.cpp LIBS regoseis_dem LABELS long)
target_include_directories(dem_core_long_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
