# analysis_tests: the analysis library on maps with closed-form answers; no ODE, no simulation.
# NOTE: tests/CMakeLists.txt finds GTest for every suite; these two lines only make this folder stand
# on its own (both are no-ops the second time).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(analysis_tests
  fixed_point_test.cpp
  floquet_test.cpp
  continuation_test.cpp
  robustness_test.cpp
  parallel_indices_test.cpp
  analysis_json_test.cpp
  bifurcation_csv_test.cpp
)
target_link_libraries(analysis_tests PRIVATE pdw::test_scratch pdw::analysis GTest::gtest_main pdw_options)
target_include_directories(analysis_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
gtest_discover_tests(analysis_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
