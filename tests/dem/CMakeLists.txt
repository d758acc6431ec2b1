# DEM tests: the solver core alone (no case files, no HDF5) unless said otherwise.
cosim_add_test(NAME test_dem_restitution SOURCES test_restitution.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_incline SOURCES test_incline.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_rigid_body SOURCES test_rigid_body.cpp LIBS dem_core LABELS quick TIMEOUT 120)
cosim_add_test(NAME test_dem_core SOURCES test_core.cpp LIBS dem_core LABELS unit TIMEOUT 60)

# The verification cases through the `dem` executable, checked by their scripts.
set(DEM_LAYOUT_CHECK "${CMAKE_SOURCE_DIR}/../shared/tools/check_layout.py" CACHE FILEPATH
    "Checker of the HDF5 layout of DESIGN.md section 4")
cosim_add_test(NAME test_dem_cases SOURCES test_cases.cpp LIBS cosim_shared LABELS quick TIMEOUT 300)
target_compile_definitions(test_dem_cases PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_dem_cases dem)
# The poured heap of superquadric stones against discs (about 15 s): verification only.
add_test(NAME verify_dem_superquadric_heap COMMAND test_dem_cases --gtest_filter=DemCases.SuperquadricHeap*
         WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(verify_dem_superquadric_heap PROPERTIES LABELS verification TIMEOUT 300
                     ENVIRONMENT COSIM_VERIFICATION=1)

# Benchmark (label bench, not part of the default run): particle-steps per CPU second of the
# packing case at 1,000 / 10,000 / 50,000 discs.
add_test(NAME bench_dem_packing COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_packing.sh ${CMAKE_BINARY_DIR}/bin/dem)
set_tests_properties(bench_dem_packing PROPERTIES LABELS bench TIMEOUT 1800)

# The case file -> Scene mapping (needs the case loader).
cosim_add_test(NAME test_dem_case_scene SOURCES test_case_scene.cpp LIBS dem_run LABELS unit TIMEOUT 60)
# A coupling window repeated (the implicit scheme): restored and run again, to the last bit.
cosim_add_test(NAME test_dem_repeat_window SOURCES test_repeat_window.cpp LIBS dem_run LABELS unit TIMEOUT 60)

# Guards: coincident discs, overlaps at the start, non-finite states (core and executable).
cosim_add_test(NAME test_dem_guards SOURCES test_guards.cpp LIBS dem_core cosim_shared LABELS unit TIMEOUT 60)
add_dependencies(test_dem_guards dem)

# The caisson on the rigid mound against the Coulomb sliding block (through the executable).
cosim_add_test(NAME test_dem_sliding_block SOURCES test_sliding_block.cpp LIBS cosim_shared LABELS quick TIMEOUT 300)
target_compile_definitions(test_dem_sliding_block PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_dem_sliding_block dem)
cosim_add_test(NAME test_dem_panels SOURCES test_panels.cpp LIBS dem_core LABELS unit TIMEOUT 60)

# dem run --replay: records written by make_interface.py (h5py), through the executable.
cosim_add_test(NAME test_dem_replay SOURCES test_replay.cpp LIBS cosim_shared LABELS quick TIMEOUT 300)
target_compile_definitions(test_dem_replay PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_dem_replay dem)
cosim_add_test(NAME test_dem_wave_pressure SOURCES test_wave_pressure.cpp LIBS dem_core LABELS unit TIMEOUT 60)
cosim_add_test(NAME test_dem_model_wave SOURCES test_model_wave.cpp LIBS dem_core cosim_shared LABELS quick TIMEOUT 300)
target_compile_definitions(test_dem_model_wave PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_dem_model_wave dem)

# Superquadric stones: mass properties, contact geometry against dense sampling, dynamics.
cosim_add_test(NAME test_dem_superquadric SOURCES test_superquadric.cpp LIBS dem_core LABELS quick TIMEOUT 300)
# The warm-started contact search against a cold one over a hopper pour (about 15 s): verification only.
add_test(NAME verify_dem_superquadric_search COMMAND test_dem_superquadric
         --gtest_filter=Superquadric.WarmSearchAgreesWithColdInAHopperPour WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(verify_dem_superquadric_search PROPERTIES LABELS verification TIMEOUT 300
                     ENVIRONMENT COSIM_VERIFICATION=1)
# Benchmark (label bench): a superquadric contact's cost against a disc contact's.
add_test(NAME bench_dem_superquadric COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_superquadric.sh ${CMAKE_BINARY_DIR}/bin/dem)
set_tests_properties(bench_dem_superquadric PROPERTIES LABELS bench TIMEOUT 1800)

# dem pack on a scaled-down mound, runs started from its file, and the paper's case coupled for
# 10 ms from its committed pack (about 15 s).
cosim_add_test(NAME test_dem_pack SOURCES test_pack.cpp LIBS cosim_shared LABELS quick TIMEOUT 300)
target_compile_definitions(test_dem_pack PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_dem_pack dem flume coupler)
# What a scene does not need is not built: no superquadric code for discs, no flume in a replay
# (start-up lines, peak memory, the executable's symbols).
add_test(NAME test_dem_lean COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_lean.py ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_CURRENT_BINARY_DIR}/lean)
set_tests_properties(test_dem_lean PROPERTIES LABELS quick TIMEOUT 300)
