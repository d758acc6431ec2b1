# Caisson breakwater co-simulator: a 2-D wave flume and a 2-D DEM, coupled through shared memory.
cmake_minimum_required(VERSION 3.25)
project(cosim VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(COSIM_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(COSIM_NATIVE "Tune for the build machine (-march=native)" OFF)
option(COSIM_WERROR "Treat warnings as errors" OFF)

# Warnings and flags every target of ours gets.
add_library(cosim_flags INTERFACE)
target_compile_options(cosim_flags INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${COSIM_WERROR}>:-Werror>
  $<$<BOOL:${COSIM_NATIVE}>:-march=native>)
if(COSIM_SANITIZE)
  target_compile_options(cosim_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(cosim_flags INTERFACE -fsanitize=address,undefined)
endif()

# Dependencies: Debian packages only (README lists each and why).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(toml11 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)
find_package(OpenMP COMPONENTS CXX)
find_package(Threads REQUIRED)

# Version string for output files: `git describe` at build time.
add_custom_target(cosim_version_file
  COMMAND ${CMAKE_COMMAND} -DSRC=${CMAKE_SOURCE_DIR} -DOUT=${CMAKE_BINARY_DIR}/generated/version.cpp
          -DFALLBACK=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${CMAKE_BINARY_DIR}/generated/version.cpp
  COMMENT "version from git describe")

enable_testing()
include(cmake/testing.cmake)

add_subdirectory(shared)
add_subdirectory(flume)
add_subdirectory(dem)
add_subdirectory(coupler)
add_subdirectory(tests)
