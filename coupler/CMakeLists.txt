add_library(coupling_schema STATIC schema.cpp)
target_link_libraries(coupling_schema PUBLIC cosim_shared)

add_library(coupler_core STATIC supervisor.cpp run.cpp)
target_include_directories(coupler_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coupler_core PUBLIC cosim_schema cosim_shared cosim_flags)

add_executable(coupler main.cpp)
target_link_libraries(coupler PRIVATE coupler_core CLI11::CLI11 cosim_flags)
