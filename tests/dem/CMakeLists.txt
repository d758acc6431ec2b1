# DEM tests: the solver core alone (no case files, no HDF5) unless said otherwise.
cosim_add_test(NAME test_dem_restitution SOURCES test_restitution.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_incline SOURCES test_incline.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_rigid_body SOURCES test_rigid_body.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_core SOURCES test_core.cpp LIBS dem_core LABELS unit TIMEOUT 60)
