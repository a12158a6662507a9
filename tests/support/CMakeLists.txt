# pdw::test_support: the helpers more than one test suite needs (files of a run, starting and
# signalling programs, reading sampled signals). Header-only helpers (command.hpp, signals.hpp, the
# inline part of run_files.hpp) need no link; process.hpp, ExpectSameRun and ForgeCheckpoint do.
find_package(GTest REQUIRED)
add_library(pdw_test_support STATIC process.cpp run_files.cpp)
add_library(pdw::test_support ALIAS pdw_test_support)
target_include_directories(pdw_test_support PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(pdw_test_support PRIVATE ${PROJECT_SOURCE_DIR}/src)  # util/fnv1a.hpp (header-only)
target_link_libraries(pdw_test_support PUBLIC GTest::gtest nlohmann_json::nlohmann_json PRIVATE pdw_options)

# pdw::test_scratch: every test program's scratch files in a folder of its own, removed when its
# tests pass (scratch_temp.cpp says why). An object library: its one object registers a gtest
# environment from a static initializer, which a static library would let the linker drop.
add_library(pdw_test_scratch OBJECT scratch_temp.cpp)
add_library(pdw::test_scratch ALIAS pdw_test_scratch)
target_link_libraries(pdw_test_scratch PUBLIC GTest::gtest PRIVATE pdw_options)
