find_package(GTest REQUIRED)
include(GoogleTest)

# The source tree, so tests can read configs/ and write nothing into it.
set(PDW_TEST_DEFINES PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PDW_BINARY="$<TARGET_FILE:pdw>")

add_executable(core_tests
  test_main.cpp
  core/config_test.cpp
  core/genome_test.cpp
  sim/step_counter_test.cpp
  sim/limit_cycle_test.cpp
  sim/foot_sensor_test.cpp
  sim/springs_test.cpp
  sim/rimless_wheel_test.cpp
  sim/simulation_test.cpp
  sim/trajectory_test.cpp
  cli/simulate_command_test.cpp
  evo/operators_test.cpp
  evo/evolution_test.cpp
)
target_link_libraries(core_tests PRIVATE pdw::core GTest::gtest pdw_options)
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(core_tests PRIVATE ${PDW_TEST_DEFINES})
add_dependencies(core_tests pdw)
set(_core_test_env "")
if(PDW_SANITIZE STREQUAL "thread")
  # ODE is not instrumented; tsan.supp says which of its reports is suppressed and why.
  set(_core_test_env "TSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tsan.supp")
endif()
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "${_core_test_env}")
add_subdirectory(reports)
add_subdirectory(render)  # render_tests (tests/render/)
add_subdirectory(analysis)  # analysis_tests (tests/analysis/)
