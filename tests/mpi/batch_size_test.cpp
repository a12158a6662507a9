#include <gtest/gtest.h>

#include "mpi/mpi_backend.hpp"

namespace pdw {
namespace {

TEST(BatchSize, GivesEachRankSeveralBatchesToBalanceSlowBodies) {
  // The paper's generation (128 new bodies) over 4 ranks of one thread: 8 a batch, 4 per rank.
  EXPECT_EQ(BatchSize(128, 4, 1), 8);
  for (int ranks : {1, 2, 3, 7, 16}) {
    for (int tasks : {16, 128, 1000}) {
      const int b = BatchSize(tasks, ranks, 1);
      EXPECT_GE((tasks + b - 1) / b, std::min(tasks, 4 * ranks) / 2) << tasks << " tasks, " << ranks << " ranks";
    }
  }
}

TEST(BatchSize, KeepsEveryThreadOfARankBusyButCapsTheBatch) {
  EXPECT_EQ(BatchSize(1000, 2, 4), 32);     // 8 per thread at most, however many tasks
  EXPECT_EQ(BatchSize(16, 2, 4), 4);        // one per thread, though four batches per rank want 2
  EXPECT_EQ(BatchSize(3, 2, 4), 2);         // never more than a rank's share
  EXPECT_EQ(BatchSize(128, 999, 1), 1);     // 1,000 ranks: one body each
  EXPECT_EQ(BatchSize(1, 1, 1), 1);
}

}  // namespace
}  // namespace pdw
