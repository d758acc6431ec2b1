cosim_add_test(NAME test_case SOURCES test_case.cpp LIBS cosim_schema LABELS unit)
cosim_add_test(NAME test_h5 SOURCES test_h5.cpp LIBS cosim_shared LABELS unit)
cosim_add_test(NAME test_cli SOURCES test_cli.cpp LIBS cosim_shared LABELS unit)
add_dependencies(test_cli coupler)
