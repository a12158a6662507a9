# walker_analysis_tests: the simulated walker as a stride map, and `pdw analyze` on real bodies.
add_executable(walker_analysis_tests
  walker_section_test.cpp
  walker_stride_map_test.cpp
  validation_models_test.cpp
)
target_link_libraries(walker_analysis_tests PRIVATE pdw::test_scratch pdw::walker_analysis GTest::gtest_main pdw_options)
target_include_directories(walker_analysis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(walker_analysis_tests PRIVATE ${PDW_TEST_DEFINES})
# NOTE: a long timeout, not a timed test: the validation models' analyses take 15 s (0.1 ms steps)
# to 60 s (0.01 ms, TheSimplestWalkersStrideMultipliersAtATenthOfTheTimeStep) of CPU, and on a
# machine shared by a load of 25 the first took 264 s of wall time.
gtest_discover_tests(walker_analysis_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200 ENVIRONMENT "${PDW_SANITIZER_TEST_ENV}")
