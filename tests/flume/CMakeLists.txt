# Flume tests. unit: fast checks of the pieces; quick: short verification in the default run;
# verification: the long runs (ctest -L verification).
cosim_add_test(NAME flume_plic SOURCES test_plic.cpp LIBS flume_core LABELS unit)
cosim_add_test(NAME flume_grid SOURCES test_grid.cpp LIBS flume_core LABELS unit)
cosim_add_test(NAME flume_poisson SOURCES test_poisson.cpp LIBS flume_core LABELS unit)
cosim_add_test(NAME flume_smoother SOURCES test_smoother.cpp LIBS flume_core LABELS unit)
set_tests_properties(flume_smoother PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
cosim_add_test(NAME flume_vof SOURCES test_vof.cpp LIBS flume_core LABELS unit)
cosim_add_test(NAME flume_case_file SOURCES test_case.cpp LIBS flume_case LABELS unit)
cosim_add_test(NAME flume_dt SOURCES test_dt.cpp LIBS flume_case LABELS unit)
cosim_add_test(NAME flume_threads SOURCES test_threads.cpp LIBS flume_case LABELS quick TIMEOUT 120)
# threads that spin at barriers on a busy machine slow the test many times over; it checks results only
set_tests_properties(flume_threads PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)

cosim_add_test(NAME flume_hydrostatic_quick SOURCES test_hydrostatic.cpp LIBS flume_case LABELS quick TIMEOUT 120)
target_compile_definitions(flume_hydrostatic_quick PRIVATE HYDROSTATIC_T_END=0.5)
cosim_add_test(NAME flume_dambreak_a10 SOURCES test_dambreak.cpp LIBS flume_case LABELS quick TIMEOUT 120)
cosim_add_test(NAME flume_sloshing_quick SOURCES test_sloshing.cpp LIBS flume_case LABELS quick TIMEOUT 120)
target_compile_definitions(flume_sloshing_quick PRIVATE SLOSHING_PERIODS=2.2)

cosim_add_test(NAME flume_hydrostatic SOURCES test_hydrostatic.cpp LIBS flume_case LABELS verification TIMEOUT 600)
target_compile_definitions(flume_hydrostatic PRIVATE HYDROSTATIC_T_END=2.0)
cosim_add_test(NAME flume_dambreak_fine SOURCES test_dambreak.cpp LIBS flume_case LABELS verification TIMEOUT 900)
target_compile_definitions(flume_dambreak_fine PRIVATE DAMBREAK_FINE=1)
cosim_add_test(NAME flume_dambreak_splash SOURCES test_dambreak.cpp LIBS flume_case LABELS stability TIMEOUT 900)
target_compile_definitions(flume_dambreak_splash PRIVATE DAMBREAK_LONG=1)
cosim_add_test(NAME flume_sloshing SOURCES test_sloshing.cpp LIBS flume_case LABELS verification TIMEOUT 900)
target_compile_definitions(flume_sloshing PRIVATE SLOSHING_PERIODS=8.2)

# Benchmark (not a timed test): the table of tests/flume/bench_dambreak.py, ctest -L bench -V.
add_test(NAME flume_bench_dambreak COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_dambreak.py
         --bin ${CMAKE_BINARY_DIR}/bin)
set_tests_properties(flume_bench_dambreak PROPERTIES LABELS bench TIMEOUT 1800)

# `flume run` end to end (needs the executable).
cosim_add_test(NAME flume_cli SOURCES test_cli.cpp LIBS cosim_shared LABELS unit TIMEOUT 120)
add_dependencies(flume_cli flume)

# Wave theories of the wave maker (flume/waves; the test takes another name than the library), and
# the cost of evaluating them over a column.
cosim_add_test(NAME flume_wave_theories SOURCES test_waves.cpp LIBS flume_waves LABELS unit)
# Inputs of the wave maker (the Bretschneider-Mitsuyasu spectrum, a recorded elevation, the start-up
# summary), the wave makers' transfer functions and the active absorber.
cosim_add_test(NAME flume_waves_input SOURCES test_waves_input.cpp LIBS flume_waves LABELS unit)
cosim_add_test(NAME flume_wavemaker SOURCES test_wavemaker.cpp LIBS flume_waves LABELS unit)
find_package(benchmark QUIET)
if(benchmark_FOUND)
  add_executable(bench_waves bench_waves.cpp)
  target_link_libraries(bench_waves PRIVATE flume_waves benchmark::benchmark cosim_flags)
  set_target_properties(bench_waves PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME flume_bench_waves COMMAND bench_waves)
  set_tests_properties(flume_bench_waves PROPERTIES LABELS bench TIMEOUT 300)
  add_executable(bench_poisson bench_poisson.cpp)
  target_link_libraries(bench_poisson PRIVATE flume_core benchmark::benchmark cosim_flags)
  target_include_directories(bench_poisson PRIVATE ${CMAKE_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/flume)
  set_target_properties(bench_poisson PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME flume_bench_poisson COMMAND bench_poisson)
  set_tests_properties(flume_bench_poisson PROPERTIES LABELS bench TIMEOUT 300)
endif()

# Guards: the pressure solve at the round-off floor, non-finite states (core and executable).
cosim_add_test(NAME flume_guards SOURCES test_guards.cpp LIBS flume_case cosim_shared LABELS unit TIMEOUT 120)
add_dependencies(flume_guards flume)
cosim_add_test(NAME flume_fine_grid SOURCES test_guards.cpp LIBS flume_case cosim_shared LABELS verification TIMEOUT 600)
target_compile_definitions(flume_fine_grid PRIVATE FLUME_FINE_GRID=1)
add_dependencies(flume_fine_grid flume)

# Regular waves in the peers' tank: generation, damping zone, gauges (quick: the incident window).
cosim_add_test(NAME flume_regular_waves_quick SOURCES test_regular_waves.cpp LIBS flume_case LABELS quick TIMEOUT 300)
target_compile_definitions(flume_regular_waves_quick PRIVATE REGULAR_WAVES_T_END=10.5)
cosim_add_test(NAME flume_regular_waves SOURCES test_regular_waves.cpp LIBS flume_case LABELS verification TIMEOUT 600)
target_compile_definitions(flume_regular_waves PRIVATE REGULAR_WAVES_T_END=20.0)

# Graded grid blocks and the wave gauges (the gauge test runs `flume run` for /probes/x).
cosim_add_test(NAME flume_graded_grid SOURCES test_graded.cpp LIBS flume_case LABELS unit)
cosim_add_test(NAME flume_gauges SOURCES test_gauges.cpp LIBS flume_case cosim_shared LABELS unit TIMEOUT 120)
add_dependencies(flume_gauges flume)

# The reflection tool (tools/wave_reflection.py, tools/waves_analysis.py) on synthetic records.
add_test(NAME flume_wave_reflection COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_wave_reflection.py)
set_tests_properties(flume_wave_reflection PROPERTIES LABELS unit TIMEOUT 120)

# The piston against Biesel's transfer function (quick: kh = 1; verification: kh 0.5 to 3).
cosim_add_test(NAME flume_piston_quick SOURCES test_piston.cpp LIBS flume_case LABELS quick TIMEOUT 300)
target_compile_definitions(flume_piston_quick PRIVATE PISTON_QUICK=1)
cosim_add_test(NAME flume_piston SOURCES test_piston.cpp LIBS flume_case LABELS verification TIMEOUT 1800)

# Active absorption at the generator against a reflecting wall (with and without it).
cosim_add_test(NAME flume_absorption SOURCES test_absorption.cpp LIBS flume_case LABELS verification TIMEOUT 900)

# The loss of a regular wave's height over 8 wavelengths.
cosim_add_test(NAME flume_wave_loss SOURCES test_wave_loss.cpp LIBS flume_case LABELS verification TIMEOUT 900)

# A solitary wave in a long flat tank: celerity, crest height, volume (quick: dx = h/10, gauges to 25 h).
cosim_add_test(NAME flume_solitary_quick SOURCES test_solitary.cpp LIBS flume_case LABELS quick TIMEOUT 300)
target_compile_definitions(flume_solitary_quick PRIVATE SOLITARY_QUICK=1 SOLITARY_T_END=7.8)
cosim_add_test(NAME flume_solitary SOURCES test_solitary.cpp LIBS flume_case LABELS verification TIMEOUT 600)
target_compile_definitions(flume_solitary PRIVATE SOLITARY_T_END=9.0)

# Irregular waves (JONSWAP) in the peers' tank: Hm0, Tp, Tm01 at the first gauge against the input sea.
cosim_add_test(NAME flume_irregular_waves SOURCES test_irregular_waves.cpp LIBS flume_case LABELS verification TIMEOUT 1800)
target_compile_definitions(flume_irregular_waves PRIVATE IRREGULAR_T_END=250.0)
# The [flume.wave] keys of the solitary and irregular inputs, a faulty t,eta file.
cosim_add_test(NAME flume_wave_input_case SOURCES test_wave_input_case.cpp LIBS flume_case LABELS unit TIMEOUT 120)

# Porous zones: the Forchheimer law through a porous column (steady and accelerating), the exact
# cut of a mound and still water in it, overlaps refused.
cosim_add_test(NAME flume_porous SOURCES test_porous.cpp LIBS flume_core LABELS unit TIMEOUT 120)
# The porous dam breaks of Lin (1998) and Liu et al. (1999) against their measured surfaces.
add_test(NAME flume_porous_dambreak COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_porous_dambreak.sh ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/porous_dambreak)
set_tests_properties(flume_porous_dambreak PROPERTIES LABELS quick TIMEOUT 300)

# The caisson: panel pressures and force in still water (hydrostatic, uplift from the pores), an
# outline off the faces refused, a moving wall as a piston against Biesel (kh = 1).
cosim_add_test(NAME flume_caisson SOURCES test_caisson.cpp LIBS flume_case LABELS quick TIMEOUT 300)
# A coupling window repeated (the implicit scheme): restored and run again, to the last bit.
cosim_add_test(NAME flume_repeat_window SOURCES test_repeat_window.cpp LIBS flume_case LABELS unit TIMEOUT 120)
# The re-cut caisson: moved 3 cells through still water, its force against the flume drawn there;
# the budget with the re-cuts' term; the pores it leaves; a shift off the uniform cells refused.
cosim_add_test(NAME flume_recut SOURCES test_recut.cpp LIBS flume_case LABELS unit TIMEOUT 300)
# The paper's forced oscillation re-cut as it moves against the small-displacement run: force, budget.
add_test(NAME flume_recut_oscillation COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_recut_oscillation.sh
         ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/recut_oscillation)
set_tests_properties(flume_recut_oscillation PROPERTIES LABELS verification TIMEOUT 1200)
# Standing waves on a fixed vertical caisson against Sainflou (force under crest and trough, profile).
add_test(NAME flume_wall_pressure COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_wall_pressure.sh ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wall_pressure)
set_tests_properties(flume_wall_pressure PROPERTIES LABELS quick TIMEOUT 300)
# The paper's forced oscillation: the two radiated heights, the walls' power against the radiated flux.
add_test(NAME flume_forced_oscillation COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_forced_oscillation.sh
         ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/forced_oscillation)
set_tests_properties(flume_forced_oscillation PROPERTIES LABELS quick TIMEOUT 600)
# Benchmark (not a timed test): the porous zones' and the panels' cost per cell-update, ctest -L bench -V.
add_test(NAME flume_bench_porous COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bench_porous.sh ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/bench_porous)
set_tests_properties(flume_bench_porous PROPERTIES LABELS bench TIMEOUT 1800)
# Waves from an internal source line: the incident height, reflection, the budget, no drift.
add_test(NAME flume_wave_source COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_wave_source.sh ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/wave_source)
set_tests_properties(flume_wave_source PROPERTIES LABELS quick TIMEOUT 300)
# The radiating right side in place of the damping zone: reflection, incident height, no drift.
add_test(NAME flume_radiating COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_radiating.sh ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/radiating)
set_tests_properties(flume_radiating PROPERTIES LABELS quick TIMEOUT 300)
# The wave makers' absorption, measured with a released hump (three 40 s runs, about 1.5 min).
add_test(NAME flume_paddle_reflection COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_paddle_reflection.sh
         ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/paddle_reflection)
set_tests_properties(flume_paddle_reflection PROPERTIES LABELS quick TIMEOUT 600)
# A partial standing wave in front of a wall keeps its heights with the step held (two 40 s runs,
# about 1.5 min).
add_test(NAME flume_standing_wave COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_standing_wave.sh ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/standing_wave)
set_tests_properties(flume_standing_wave PROPERTIES LABELS verification TIMEOUT 900)
# The same over kh 0.5 / 1.5 / 2.0 with linear waves (45 s each, about 1.5 min).
add_test(NAME flume_radiating_kh COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/test_radiating.sh ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/radiating_kh 2.6394553 1.0888545 0.9137253)
set_tests_properties(flume_radiating_kh PROPERTIES LABELS verification TIMEOUT 900)
# A scene without porous cells builds no porous model: the start-up line of what was constructed
# and the peak memory, with and without a porous crest.
add_test(NAME flume_lean COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test_lean.py ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_CURRENT_BINARY_DIR}/lean)
set_tests_properties(flume_lean PROPERTIES LABELS quick TIMEOUT 300)
# Benchmark (not a timed test): wall and peak memory with and without a porous zone, discs against
# superquadrics, the DEM's replay against the flume of its case (ctest -L bench -V).
add_test(NAME bench_lean COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench_lean.py ${CMAKE_BINARY_DIR}/bin
         ${CMAKE_CURRENT_BINARY_DIR}/bench_lean)
set_tests_properties(bench_lean PROPERTIES LABELS bench TIMEOUT 1800)
