# hostile_tests: the hostile-input corpus (cases/*.cases, format in README.md). Each case is one
# ctest test named Corpus/Hostile.Case/NAME, labelled "hostile".
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(hostile_tests hostile_test.cpp sanitizer_test.cpp)
target_link_libraries(hostile_tests PRIVATE pdw::test_scratch pdw::reports_synthetic GTest::gtest_main pdw_options)
target_compile_definitions(hostile_tests PRIVATE
  PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDW_BINARY="$<TARGET_FILE:pdw>"
  PDW_HOSTILE_CASES="${CMAKE_CURRENT_SOURCE_DIR}/cases"
  # sanitizer_test.cpp: whether this build has UBSan (the asan preset), whose reports must be fatal.
  PDW_SANITIZE_UNDEFINED=$<IF:$<STREQUAL:${PDW_SANITIZE},address>,1,0>
  # hostile_test.cpp: the tsan preset, under which a file-size limit kills pdw at start-up.
  PDW_SANITIZE_THREAD=$<IF:$<STREQUAL:${PDW_SANITIZE},thread>,1,0>)
add_dependencies(hostile_tests pdw)
# Adding a case changes no source file: rerun discovery whenever a .cases file changes.
file(GLOB _hostile_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.cases)
set_property(TARGET hostile_tests APPEND PROPERTY LINK_DEPENDS ${_hostile_cases})
gtest_discover_tests(hostile_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT 300 LABELS hostile ENVIRONMENT "${PDW_SANITIZER_TEST_ENV}")
