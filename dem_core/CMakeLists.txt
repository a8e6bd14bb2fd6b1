add_library(regoseis_dem INTERFACE)
