#include "mpi/mpi_session.hpp"

#include <mpi.h>

#include <algorithm>
#include <stdexcept>
#include <thread>

namespace pdw {

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (provided < MPI_THREAD_FUNNELED) {
    MPI_Finalize();
    throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED");
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

int MpiSession::DefaultWorkers() const {
  MPI_Comm node;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  int on_node = 1, master_here = 0;
  MPI_Comm_size(node, &on_node);
  const int is_master = size_ > 1 && rank_ == 0 ? 1 : 0;
  MPI_Allreduce(&is_master, &master_here, 1, MPI_INT, MPI_MAX, node);
  MPI_Comm_free(&node);
  const int evaluating = std::max(1, on_node - master_here);
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::max(1, cores / evaluating);
}

}  // namespace pdw
