# Code the three executables share: case files, HDF5 and XDMF output, the command-line frame.
add_library(cosim_shared STATIC
  case.cpp h5.cpp checkpoint.cpp xdmf.cpp interrupt.cpp run_schema.cpp columns.cpp cpus.cpp
  ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_dependencies(cosim_shared cosim_version_file)
set_source_files_properties(${CMAKE_BINARY_DIR}/generated/version.cpp PROPERTIES GENERATED TRUE)
target_include_directories(cosim_shared PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cosim_shared
  PUBLIC fmt::fmt cosim_flags
  PRIVATE toml11::toml11 hdf5::hdf5)
target_compile_definitions(cosim_shared PRIVATE ${HDF5_DEFINITIONS})

# The top of every executable: the command-line frame and the schema of every case key (each
# module declares its own keys; every executable validates the whole case file, so a typo in
# [dem] is caught by the flume too).
add_library(cosim_schema STATIC schema_all.cpp cli.cpp)
target_link_libraries(cosim_schema PUBLIC cosim_shared PRIVATE flume_schema dem_schema coupling_schema CLI11::CLI11)
