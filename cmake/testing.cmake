# cosim_add_test(NAME name SOURCES a.cpp ... LIBS lib ... LABELS unit|quick|verification|bench|stability
#                [TIMEOUT s])
# One GoogleTest executable per call, registered with CTest under its labels. Test executables
# land in build/tests/ so that build/bin/ holds only the product's executables.
find_package(GTest REQUIRED)
function(cosim_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main cosim_flags)
  target_compile_definitions(${T_NAME} PRIVATE
    COSIM_SOURCE_DIR="${CMAKE_SOURCE_DIR}" COSIM_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 600)
  endif()
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(${T_NAME} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT})
endfunction()
