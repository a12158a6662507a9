#include "mpi/launcher.hpp"

#include <algorithm>
#include <cstdlib>
#include <utility>
#include <string>

namespace pdw {
namespace {

int EnvInt(const char* name, int fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  const long x = std::strtol(v, &end, 10);
  return *end == '\0' && x >= 0 && x < (1L << 30) ? static_cast<int>(x) : fallback;
}

}  // namespace

LaunchInfo LauncherEnvironment() {
  LaunchInfo l;
  // NOTE: SLURM_NTASKS is not read: it is also set for the batch script itself, a single process.
  for (auto [rank, size] : {std::pair{"OMPI_COMM_WORLD_RANK", "OMPI_COMM_WORLD_SIZE"},
                            std::pair{"PMIX_RANK", ""}, std::pair{"PMI_RANK", "PMI_SIZE"},
                            std::pair{"SLURM_PROCID", "SLURM_STEP_NUM_TASKS"}}) {
    const int r = EnvInt(rank, -1);
    if (r < 0) continue;
    l.rank = r;
    // A launcher that names the rank but not the size still says there are more ranks than this.
    l.size = std::max(*size ? EnvInt(size, 1) : 1, r + 1);
    break;
  }
  return l;
}

}  // namespace pdw
