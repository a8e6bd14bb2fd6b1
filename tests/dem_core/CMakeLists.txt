regoseis_test(dem_core_tests
  SOURCES hertz_collision_test.cpp chain_wave_test.cpp conservation_test.cpp neighbor_list_test.cpp friction_test.cpp piston_test.cpp background_drag_test.cpp friction_mobilisation_test.cpp determinism_test.cpp validation_test.cpp cohesion_test.cpp hard_cases_test.cpp restart_test.cpp
  LIBS regoseis_dem regoseis_validation)
target_include_directories(dem_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
