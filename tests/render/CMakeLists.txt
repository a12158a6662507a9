# render_tests: the renderer's golden images, sanity checks, video decoding and `pdw render` errors.
# Goldens live in golden/; re-bless them deliberately with scripts/bless-goldens (never in CI).
# Self-contained: these repeat harmlessly if tests/CMakeLists.txt already found GTest.
find_package(GTest REQUIRED)
include(GoogleTest)
pkg_check_modules(RENDER_TEST_FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)

add_executable(render_tests
  image_test.cpp
  playback_test.cpp
  camera_test.cpp
  chronophotograph_test.cpp
  golden_test.cpp
  scene_test.cpp
  video_encoder_test.cpp
  render_command_test.cpp
  render_signal_test.cpp
)
target_include_directories(render_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(render_tests PRIVATE pdw::test_scratch pdw::render pdw::evo pdw::test_support GTest::gtest_main PkgConfig::RENDER_TEST_FFMPEG pdw_options)
target_compile_definitions(render_tests PRIVATE
  PDW_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PDW_BINARY="$<TARGET_FILE:pdw>"
  PDW_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  PDW_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/golden_out")
add_dependencies(render_tests pdw)
# PDW_SANITIZER_TEST_ENV (tests/CMakeLists.txt): the suppressions for Mesa and ODE under sanitizers.
gtest_discover_tests(render_tests DISCOVERY_TIMEOUT 60
                     PROPERTIES TIMEOUT ${PDW_SLOW_TEST_TIMEOUT} LABELS render ENVIRONMENT "${PDW_SANITIZER_TEST_ENV}")
