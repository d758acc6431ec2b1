add_library(flume_schema STATIC schema.cpp)
target_link_libraries(flume_schema PUBLIC cosim_shared)

# The solver core: plain config structs in, arrays out (no case files, no HDF5).
add_library(flume_core STATIC
  grid.cpp plic.cpp favor.cpp vof.cpp poisson.cpp
  advection.cpp viscosity.cpp gravity.cpp
  flume.cpp probes.cpp boundary.cpp boundary_wall.cpp boundary_open.cpp boundary_wavemaker.cpp boundary_piston.cpp boundary_radiating.cpp damping.cpp porous.cpp caisson.cpp wave_source.cpp)
target_include_directories(flume_core PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/shared)
target_link_libraries(flume_core PUBLIC Eigen3::Eigen flume_waves PRIVATE fmt::fmt cosim_flags)
if(OpenMP_CXX_FOUND)
  target_link_libraries(flume_core PUBLIC OpenMP::OpenMP_CXX)
endif()

# Case file -> flume::Config, for the executable and the tests.
add_library(flume_case STATIC case_config.cpp)
target_link_libraries(flume_case PUBLIC flume_core cosim_schema cosim_shared PRIVATE cosim_flags)

add_executable(flume main.cpp run.cpp checkpoint.cpp)
target_link_libraries(flume PRIVATE flume_case flume_core coupler_transport cosim_schema cosim_shared CLI11::CLI11 cosim_flags)

# Wave theories for the wave maker (linear, Stokes II and V, solitary, stream function, cnoidal,
# irregular seas, recorded elevations, wave makers and absorbers); not yet used by the solver.
# Eigen stays private: no header of the library exposes it.
add_library(flume_waves STATIC
  waves/dispersion.cpp waves/wave_theory.cpp waves/airy.cpp waves/stokes2.cpp waves/solitary.cpp
  waves/stream_function.cpp waves/stokes5.cpp waves/elliptic.cpp waves/cnoidal.cpp waves/irregular.cpp
  waves/time_series.cpp waves/summary.cpp waves/wavemaker.cpp waves/absorption.cpp)
target_include_directories(flume_waves PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(flume_waves PRIVATE Eigen3::Eigen cosim_flags)
