# mpi_tests: pdw evolve under mpirun --oversubscribe (only when pdw is built with MPI).
add_executable(mpi_tests ../test_main.cpp mpi_evolve_test.cpp)
target_link_libraries(mpi_tests PRIVATE pdw::core GTest::gtest pdw_options)
target_include_directories(mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(mpi_tests PRIVATE ${PDW_TEST_DEFINES} PDW_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(mpi_tests pdw)
# NOTE: CI runs as root, and OpenMPI refuses root unless told twice.
gtest_discover_tests(mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
