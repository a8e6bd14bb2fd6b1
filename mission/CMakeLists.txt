# mission: applies calibrated laws to mission events. Links the laws, never the DEM.
add_library(regoseis_mission INTERFACE)
