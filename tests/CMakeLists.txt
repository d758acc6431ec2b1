add_subdirectory(shared)
add_subdirectory(coupler)
add_subdirectory(flume)
add_subdirectory(dem)
