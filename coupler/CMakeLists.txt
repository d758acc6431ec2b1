add_library(coupling_schema STATIC schema.cpp)
target_link_libraries(coupling_schema PUBLIC cosim_shared)

# Transport (the shared-memory segment), endpoints (a solver's side) and the window scheme:
# flume and dem link this library to take part in a coupled run.
add_library(coupler_transport STATIC segment.cpp endpoint.cpp scheme.cpp relaxation.cpp checkpoint.cpp)
target_include_directories(coupler_transport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coupler_transport PUBLIC cosim_shared Boost::headers Threads::Threads rt cosim_flags)

add_library(coupler_core STATIC supervisor.cpp run.cpp bench.cpp added_mass.cpp)
target_include_directories(coupler_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coupler_core PUBLIC coupler_transport cosim_schema cosim_shared CLI11::CLI11 cosim_flags)

add_executable(coupler main.cpp)
target_link_libraries(coupler PRIVATE coupler_core CLI11::CLI11 cosim_flags)

# `coupler study`: sweeps of runs, error against wall time (its metric and plot are in tools/).
add_library(coupler_study STATIC study.cpp)
target_include_directories(coupler_study PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(coupler_study PUBLIC coupler_core cosim_schema cosim_shared toml11::toml11 cosim_flags)
target_compile_definitions(coupler_study PRIVATE COSIM_TOOLS_DIR="${CMAKE_SOURCE_DIR}/tools")
target_link_libraries(coupler PRIVATE coupler_study)
