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
