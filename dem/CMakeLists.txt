add_library(dem_schema STATIC schema.cpp)
target_link_libraries(dem_schema PUBLIC cosim_shared)

# The solver core: plain structs in, no case loader, no HDF5 (tests and benches build on it alone).
add_library(dem_core STATIC
  model.cpp contact_law.cpp neighbor_list.cpp contact_forces.cpp contact_superquadric.cpp gravity.cpp forcing.cpp
  integrate.cpp stability.cpp simulation.cpp scenes.cpp start_overlap.cpp mound.cpp panels.cpp wave_pressure.cpp
  model_wave.cpp pack.cpp)
target_include_directories(dem_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(dem_core PRIVATE cosim_flags fmt::fmt PUBLIC flume_waves)
if(OpenMP_CXX_FOUND)
  target_link_libraries(dem_core PUBLIC OpenMP::OpenMP_CXX)
endif()

# The case file -> Scene mapping and the run (case loader, HDF5 output).
add_library(dem_run STATIC case_scene.cpp run.cpp replay.cpp checkpoint.cpp)
target_link_libraries(dem_run PUBLIC dem_core coupler_transport cosim_schema cosim_shared PRIVATE fmt::fmt cosim_flags)

add_executable(dem main.cpp)
target_link_libraries(dem PRIVATE dem_run cosim_schema cosim_shared CLI11::CLI11 cosim_flags)
