#pragma once
// Which rank of a parallel launch this process is, read from the launcher's environment before MPI
// is initialised (and in builds without MPI). main() uses it to let only rank 0 speak, so a bad
// command line is refused once, not once per rank; `pdw evolve` uses it to refuse a multi-rank
// launch of a build without MPI (every rank would run its own evolution into the same folder).

namespace pdw {

struct LaunchInfo {
  int rank = 0;  ///< this process's rank (0 when not launched by mpirun/srun)
  int size = 1;  ///< processes in the launch (1 when not launched by mpirun/srun)
};

/// True when this process is one of several launched together: only then does pdw use MPI
/// (`mpirun -np 1` runs as a plain process, on threads).
inline bool IsParallelLaunch(const LaunchInfo& l) { return l.size > 1; }

/// Reads OpenMPI's OMPI_COMM_WORLD_RANK/SIZE, PMIx's PMIX_RANK, PMI's PMI_RANK/PMI_SIZE and Slurm's
/// per-step SLURM_PROCID/SLURM_STEP_NUM_TASKS, in that order. Thread-safe (reads the environment).
LaunchInfo LauncherEnvironment();

}  // namespace pdw
