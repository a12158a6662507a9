find_package(GTest REQUIRED)
include(GoogleTest)
add_subdirectory(support)  # pdw::test_support: helpers shared by several suites (tests/support/)

# The source tree, so tests can read configs/ and write nothing into it.
set(PDW_TEST_DEFINES PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PDW_BINARY="$<TARGET_FILE:pdw>")

add_executable(core_tests
  test_main.cpp
  core/config_test.cpp
  core/config_base_genome_test.cpp
  core/genome_test.cpp
  core/config_fields_test.cpp
  core/config_noise_test.cpp
  core/input_file_test.cpp
  sim/step_counter_test.cpp
  sim/limit_cycle_test.cpp
  sim/gait_test.cpp
  sim/foot_sensor_test.cpp
  sim/springs_test.cpp
  sim/rimless_wheel_test.cpp
  sim/simulation_test.cpp
  sim/sim_state_test.cpp
  sim/aligned_steps_test.cpp
  sim/body_layout_test.cpp
  sim/torso_spring_test.cpp
  sim/metrics_test.cpp
  sim/trajectory_test.cpp
  sim/evaluate_stop_test.cpp
  sim/certified_fitness_test.cpp
  sim/staged_fitness_test.cpp
  sim/evaluation_noise_test.cpp
  sim/wide_feet_test.cpp
  cli/simulate_command_test.cpp
  cli/analyze_command_test.cpp
  cli/simulate_signal_test.cpp
  cli/fixed_genes_test.cpp
  cli/numeric_option_test.cpp
  evo/operators_test.cpp
  evo/evolution_test.cpp
  evo/shipped_configs_test.cpp
  evo/determinism_test.cpp
  evo/evaluator_test.cpp
  evo/evaluator_noise_test.cpp
  evo/evolution_noise_test.cpp
  evo/run_format_test.cpp
  evo/run_directory_test.cpp
  evo/map_elites_test.cpp
  evo/cmaes_test.cpp
  evo/search_ga_test.cpp
  evo/ga_restart_test.cpp
  evo/ga_islands_test.cpp
  evo/evolution_hall_test.cpp
  evo/evolution_stop_certified_test.cpp
  evo/search_cmaes_test.cpp
  evo/search_portfolio_test.cpp
  evo/search_map_elites_test.cpp
  refine/launch_refinement_test.cpp
  refine/champion_certification_test.cpp
)
target_link_libraries(core_tests PRIVATE pdw::test_scratch pdw::evo pdw::refine pdw::test_support GTest::gtest pdw_options)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(core_tests PRIVATE ${PDW_TEST_DEFINES})
add_dependencies(core_tests pdw)
# Sanitizer builds: third-party libraries (ODE, Mesa) are not instrumented, and what the sanitizers
# report inside them is suppressed by library, each entry with its reason, in tsan.supp and
# lsan.supp. Every suite sets this environment, and the pdw processes a test starts inherit it.
set(PDW_SANITIZER_TEST_ENV "")
if(PDW_SANITIZE STREQUAL "thread")
  set(PDW_SANITIZER_TEST_ENV "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
elseif(PDW_SANITIZE STREQUAL "address")
  set(PDW_SANITIZER_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
# The reports' and renderer's tests start pdw, Mesa and a headless browser: about 10 times slower
# under a sanitizer, where one (ReportBrowser) took 119 s of its 120 on a shared machine. Their
# time limits are scaled there; the checks are the same.
set(PDW_SLOW_TEST_TIMEOUT 120)
if(PDW_SANITIZE)
  set(PDW_SLOW_TEST_TIMEOUT 600)
endif()
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "${PDW_SANITIZER_TEST_ENV}")
add_subdirectory(reports)
add_subdirectory(render)  # render_tests (tests/render/)
if(PDW_HAVE_MPI)
  add_subdirectory(mpi)  # mpi_tests (tests/mpi/): pdw evolve under mpirun
endif()
add_subdirectory(hostile) # hostile_tests: the hostile-input corpus (tests/hostile/cases/)
add_subdirectory(analysis)  # analysis_tests (tests/analysis/)
add_subdirectory(validation)  # validation_tests (tests/validation/): the classic passive walkers
add_subdirectory(walker_analysis)  # walker_analysis_tests (tests/walker_analysis/)
