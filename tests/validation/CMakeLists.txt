# validation_tests: the classic passive walkers (compass gait, simplest walker) in pdw's own ODE
# pipeline, against an independent integration of the published models (reference_models.hpp) and
# the published numbers (docs/validation.md).
find_package(GTest REQUIRED)
include(GoogleTest)
add_executable(validation_tests
  ${PROJECT_SOURCE_DIR}/tests/test_main.cpp
  reference_models_test.cpp
  planar_mode_test.cpp
  point_mass_test.cpp
  scuffing_test.cpp
  published_walkers_test.cpp
)
target_link_libraries(validation_tests PRIVATE pdw::test_scratch pdw::sim GTest::gtest pdw_options)
target_include_directories(validation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(validation_tests PRIVATE PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(validation_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "${PDW_SANITIZER_TEST_ENV}")

# The slope sweep behind `make -f Makefile.experiments validation` (docs/validation.md).
add_executable(validation_sweep validation_sweep.cpp)
target_link_libraries(validation_sweep PRIVATE pdw::sim pdw_options)
target_include_directories(validation_sweep PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests)
target_compile_definitions(validation_sweep PRIVATE PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
