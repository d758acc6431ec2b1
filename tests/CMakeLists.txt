add_subdirectory(shared)
add_subdirectory(flume)
add_subdirectory(dem)
