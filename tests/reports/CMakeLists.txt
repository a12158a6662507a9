# reports_tests: pdw report from small runs, and its page in a headless browser.
# NOTE: tests/CMakeLists.txt finds GTest for every suite; these two lines only make this folder stand
# on its own (both are no-ops the second time).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(reports_tests
  report_test.cpp
  champion_gait_test.cpp
  search_figures_test.cpp
  search_summary_test.cpp
  run_data_test.cpp
  report_browser_test.cpp
  escape_test.cpp
  process_test.cpp
)
target_link_libraries(reports_tests PRIVATE pdw::test_scratch pdw::reports pdw::reports_synthetic GTest::gtest_main pdw_options)
target_include_directories(reports_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(reports_tests PRIVATE PDW_BINARY="$<TARGET_FILE:pdw>" PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(reports_tests pdw)
gtest_discover_tests(reports_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${PDW_SLOW_TEST_TIMEOUT} ENVIRONMENT "${PDW_SANITIZER_TEST_ENV}")
