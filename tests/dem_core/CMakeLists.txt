regoseis_test(dem_core_tests
  SOURCES hertz_collision_test.cpp energy_ledger_test.cpp chain_wave_test.cpp conservation_test.cpp neighbor_list_test.cpp friction_test.cpp piston_test.cpp background_drag_test.cpp friction_mobilisation_test.cpp determinism_test.cpp validation_test.cpp cohesion_test.cpp hard_cases_test.cpp history_hard_cases_test.cpp restart_test.cpp
    contact_laws_test.cpp force_loop_laws_test.cpp thread_blocks_test.cpp pair_blocks_test.cpp pair_geometry_test.cpp staggered_allocator_test.cpp
  LIBS regoseis_dem regoseis_validation)
target_include_directories(dem_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The 1e5-step energy drift of a random packing: labelled long (70 s under the
# sanitizers, which run the same code in the shorter tests above).
regoseis_test(dem_core_long_tests SOURCES elastic_packing_test.cpp LIBS regoseis_dem LABELS long)
target_include_directories(dem_core_long_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The pair loops of the optimised build call no law out of line (the
# sanitizers' -O1 build inlines by other rules, so it is not asked).
if(CMAKE_BUILD_TYPE STREQUAL "Release" AND NOT REGOSEIS_SANITIZE)
  add_test(NAME PairLoop.EveryKernelsLawsAreInlinedIntoItsVectorLoop
    COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/pair_loop_inlined_test.sh $<TARGET_FILE:regoseis>)
  set_tests_properties(PairLoop.EveryKernelsLawsAreInlinedIntoItsVectorLoop PROPERTIES SKIP_RETURN_CODE 77)
endif()
