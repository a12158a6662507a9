# mpi_tests: pdw evolve and pdw analyze under mpirun --oversubscribe, and the batch sizes (only when
# pdw is built with MPI).
add_executable(mpi_tests ../test_main.cpp mpi_evolve_test.cpp mpi_analyze_test.cpp batch_size_test.cpp launcher_test.cpp)
target_link_libraries(mpi_tests PRIVATE pdw::test_scratch pdw::mpi pdw::test_support GTest::gtest pdw_options)  # pdw::mpi brings the evaluation seam
target_include_directories(mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_definitions(mpi_tests PRIVATE ${PDW_TEST_DEFINES} PDW_MPIEXEC="${MPIEXEC_EXECUTABLE}")
add_dependencies(mpi_tests pdw)
# CI runs as root: the test program sets OpenMPI's two variables for root itself (see
# mpi_evolve_test.cpp; gtest_discover_tests splits an ENVIRONMENT list of two at its ';').
# Under a sanitizer preset the suppressions reach mpirun, and through it every rank (tests/CMakeLists.txt).
# NOTE: under asan the ranks unwind every allocation fully (slower): Open MPI's leaks are matched by
# frames that only the slow unwinder reaches (tests/lsan.supp says why).
set(_mpi_sanitizer_env "${PDW_SANITIZER_TEST_ENV}")
if(PDW_SANITIZE STREQUAL "address")
  string(APPEND _mpi_sanitizer_env ":fast_unwind_on_malloc=0")
endif()
gtest_discover_tests(mpi_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900 ENVIRONMENT "${_mpi_sanitizer_env}")

# scripts/slurm/try_local_slurm as tests: evolve.sbatch through a real one-node Slurm, with a time
# limit's warning, a requeue and a resume (docs/cluster.md). 5 to 10 minutes each (Slurm holds a
# requeued job about two minutes), so only with -DPDW_TEST_SLURM=ON; where Slurm is not installed
# the script exits 77 and ctest reports the test as skipped.
option(PDW_TEST_SLURM "Add the tests that run scripts/slurm/evolve.sbatch through a real local Slurm" OFF)
if(PDW_TEST_SLURM)
  foreach(launch srun mpirun)
    add_test(NAME SlurmLocal.${launch}
             COMMAND ${PROJECT_SOURCE_DIR}/scripts/slurm/try_local_slurm --launch ${launch} --pdw $<TARGET_FILE:pdw>)
    # NOTE: RUN_SERIAL: both start daemons on the same ports.
    set_tests_properties(SlurmLocal.${launch} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 1500 LABELS slurm RUN_SERIAL ON)
  endforeach()
endif()
