# DEM tests: the solver core alone (no case files, no HDF5) unless said otherwise.
cosim_add_test(NAME test_dem_restitution SOURCES test_restitution.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_incline SOURCES test_incline.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_rigid_body SOURCES test_rigid_body.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_core SOURCES test_core.cpp LIBS dem_core LABELS unit TIMEOUT 60)

# The verification cases through the `dem` executable, checked by their scripts.
set(DEM_LAYOUT_CHECK "${CMAKE_SOURCE_DIR}/../shared/tools/check_layout.py" CACHE FILEPATH
    "Checker of the HDF5 layout of DESIGN.md section 4")
cosim_add_test(NAME test_dem_cases SOURCES test_cases.cpp LABELS quick TIMEOUT 300)
target_compile_definitions(test_dem_cases PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_dem_cases dem)
