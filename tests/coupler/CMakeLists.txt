cosim_add_test(NAME test_transport SOURCES test_transport.cpp LIBS coupler_transport LABELS unit)
# The implicit scheme's passes and the explicit schemes' runaway watch, with stand-in partners.
cosim_add_test(NAME test_coupler_implicit SOURCES test_implicit.cpp LIBS coupler_transport LABELS unit TIMEOUT 60)

# `coupler run` end to end (the three executables) on cases/verification/coupled_caisson.toml.
set(DEM_LAYOUT_CHECK "${CMAKE_SOURCE_DIR}/../shared/tools/check_layout.py" CACHE FILEPATH
    "Checker of the HDF5 layout of DESIGN.md section 4")
cosim_add_test(NAME test_coupled_run SOURCES test_coupled_run.cpp LIBS cosim_shared LABELS quick TIMEOUT 600)
target_include_directories(test_coupled_run PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
target_compile_definitions(test_coupled_run PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_coupled_run coupler flume dem)
# Its implicit-scheme checks (an implicit run, its replay, the explicit runaway) as an entry of
# their own, so that CTest runs them beside the rest.
set_tests_properties(test_coupled_run PROPERTIES ENVIRONMENT "GTEST_FILTER=-Implicit.*:Explicit.*")
add_test(NAME test_coupled_implicit COMMAND test_coupled_run WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(test_coupled_implicit PROPERTIES LABELS quick TIMEOUT 600
                     ENVIRONMENT "GTEST_FILTER=Implicit.*:Explicit.*")

# The paper's forced oscillation prescribed by the DEM through the coupler, against the flume alone.
cosim_add_test(NAME test_coupled_forced_oscillation SOURCES test_forced_oscillation_coupled.cpp LIBS cosim_shared
               LABELS quick TIMEOUT 600)
target_include_directories(test_coupled_forced_oscillation PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
target_compile_definitions(test_coupled_forced_oscillation PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_coupled_forced_oscillation coupler flume dem)

# The bare shared-memory round trip, beside `coupler bench` (tests/coupler/bench_exchange.sh).
add_executable(bench_shm_floor bench_shm_floor.cpp)
target_link_libraries(bench_shm_floor PRIVATE cosim_flags)
set_target_properties(bench_shm_floor PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)

# `coupler bench` in both layouts: the payload of every window, and faults (a few seconds).
cosim_add_test(NAME test_bench_layouts SOURCES test_bench_layouts.cpp LIBS cosim_shared LABELS quick TIMEOUT 300)
target_include_directories(test_bench_layouts PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
target_compile_definitions(test_bench_layouts PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_bench_layouts coupler)

# `coupler study` on a tiny dam-break sweep: rows, metric, Pareto marking, skip on rerun, bad files.
cosim_add_test(NAME test_study SOURCES test_study.cpp LIBS coupler_study LABELS quick TIMEOUT 300)
target_include_directories(test_study PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
target_compile_definitions(test_study PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_study coupler flume)
# The caisson metrics of tools/study_metric.py on a dem.h5 with known answers (a limit cycle that
# starts half-way: caisson_force_range).
add_test(NAME test_study_metric COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_study_metric.py
         ${CMAKE_CURRENT_BINARY_DIR}/study_metric)
set_tests_properties(test_study_metric PROPERTIES LABELS unit TIMEOUT 60)

# The start-up estimate of the caisson's horizontal added mass (REFERENCES.md 4.2) on the shipped cases.
cosim_add_test(NAME test_coupler_added_mass SOURCES test_added_mass.cpp LIBS coupler_core LABELS unit TIMEOUT 60)

# Checkpoints and `coupler run --restart`: a killed and a terminated run continued to the same bits.
cosim_add_test(NAME test_coupled_restart SOURCES test_coupled_restart.cpp LIBS cosim_shared LABELS quick TIMEOUT 900)
target_include_directories(test_coupled_restart PRIVATE ${CMAKE_SOURCE_DIR}/tests/dem)
target_compile_definitions(test_coupled_restart PRIVATE DEM_LAYOUT_CHECK="${DEM_LAYOUT_CHECK}")
add_dependencies(test_coupled_restart coupler flume dem)
cosim_add_test(NAME test_coupler_growth_watch SOURCES test_growth_watch.cpp LIBS coupler_transport LABELS unit TIMEOUT 60)
