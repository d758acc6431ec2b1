add_library(dem_schema STATIC schema.cpp)
target_link_libraries(dem_schema PUBLIC cosim_shared)

add_executable(dem main.cpp)
target_link_libraries(dem PRIVATE cosim_schema cosim_shared CLI11::CLI11 cosim_flags)
