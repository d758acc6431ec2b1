# Stability suite (ctest -L stability): the cases of cases/stability/ at their limits, run by the
# executables; tests/stability/test_stability.py checks messages, NaN, volume and energy.
foreach(name stiff_contact cfl_limit sloshing_violent caisson_displacement breaking_wave light_caisson)
  add_test(NAME stability_${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_stability.py ${name}
                   --bin ${CMAKE_BINARY_DIR}/bin --out ${CMAKE_CURRENT_BINARY_DIR}/out)
  set_tests_properties(stability_${name} PROPERTIES LABELS stability TIMEOUT 300)
endforeach()
