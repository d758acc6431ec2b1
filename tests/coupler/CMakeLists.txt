cosim_add_test(NAME test_transport SOURCES test_transport.cpp LIBS coupler_transport LABELS unit)
