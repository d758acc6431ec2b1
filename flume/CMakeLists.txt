add_library(flume_schema STATIC schema.cpp)
target_link_libraries(flume_schema PUBLIC cosim_shared)

add_executable(flume main.cpp)
target_link_libraries(flume PRIVATE cosim_schema cosim_shared CLI11::CLI11 cosim_flags)
