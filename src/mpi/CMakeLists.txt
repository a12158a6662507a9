# pdw::mpi: the launcher's environment (always), and the MPI evaluation backend when CMake's FindMPI
# finds an MPI (Debian: libopenmpi-dev). Without MPI pdw is the same program on threads only.
option(PDW_MPI "Build the MPI evaluation backend when an MPI library is found" ON)

add_library(pdw_mpi launcher.cpp)
add_library(pdw::mpi ALIAS pdw_mpi)
# NOTE: the evaluation seam lives in pdw::evo once the per-layer library split is in; pdw::core before.
if(TARGET pdw::evo)
  target_link_libraries(pdw_mpi PUBLIC pdw::evo PRIVATE pdw_options)
else()
  target_link_libraries(pdw_mpi PUBLIC pdw::core PRIVATE pdw_options)
endif()

if(PDW_MPI)
  # NOTE: MPI's C API from C++ (the project enables no C compiler); the C++ bindings are skipped:
  # they were deprecated in MPI-2.2 and removed in MPI-3.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
endif()
if(PDW_MPI AND MPI_CXX_FOUND)
  target_sources(pdw_mpi PRIVATE mpi_session.cpp mpi_backend.cpp)
  target_link_libraries(pdw_mpi PUBLIC MPI::MPI_CXX)
  target_compile_definitions(pdw_mpi PUBLIC PDW_WITH_MPI=1)
  set(PDW_HAVE_MPI ON CACHE INTERNAL "pdw is built with the MPI backend")
  message(STATUS "pdw: MPI backend on (${MPIEXEC_EXECUTABLE})")
else()
  set(PDW_HAVE_MPI OFF CACHE INTERNAL "pdw is built with the MPI backend")
  message(STATUS "pdw: MPI backend off (threads only)")
endif()
