add_library(coupling_schema STATIC schema.cpp)
target_link_libraries(coupling_schema PUBLIC cosim_shared)

add_executable(coupler main.cpp)
target_link_libraries(coupler PRIVATE cosim_schema cosim_shared CLI11::CLI11 cosim_flags)
