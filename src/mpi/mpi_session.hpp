#pragma once
// The MPI library's lifetime (STYLE 4: one RAII owner for every C resource): MPI_Init_thread at
// construction, MPI_Finalize at destruction. Only the thread that made the session calls MPI
// (MPI_THREAD_FUNNELED); evaluation threads never do.

namespace pdw {

class MpiSession {
 public:
  /// Initialises MPI (at most one session per process; pdw passes no arguments to MPI). Throws
  /// std::runtime_error if MPI cannot give MPI_THREAD_FUNNELED.
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  int rank() const { return rank_; }  ///< in MPI_COMM_WORLD, 0 .. size() - 1
  int size() const { return size_; }  ///< ranks in MPI_COMM_WORLD (>= 1)

  /// Evaluation threads that share this rank's node: the node's cores divided among the ranks on it
  /// that evaluate (rank 0 only dispatches when size() > 1, so it does not count). Collective: every
  /// rank must call it.
  int DefaultWorkers() const;

 private:
  int rank_ = 0;
  int size_ = 1;
};

}  // namespace pdw
