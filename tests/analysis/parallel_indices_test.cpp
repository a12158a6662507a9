// ForEachIndex: the independent pieces of an analysis or of a batch on threads
// (util/parallel_indices.hpp).

#include "util/parallel_indices.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace pdw {
namespace {

// Would fail were an index skipped or handed to two threads (a racy counter), or were the
// threads beyond the count started on nothing and left to run past the end.
TEST(ForEachIndex, CallsEveryIndexExactlyOnceForAnyNumberOfThreads) {
  for (int count : {0, 1, 7, 64}) {
    for (int threads : {1, 2, 3, 100}) {
      std::vector<std::atomic<int>> calls(static_cast<std::size_t>(count));
      ForEachIndex(count, threads, [&](int i) {
        ASSERT_GE(i, 0);
        ASSERT_LT(i, count);
        ++calls[static_cast<std::size_t>(i)];
      });
      for (int i = 0; i < count; ++i) EXPECT_EQ(calls[static_cast<std::size_t>(i)].load(), 1) << "count " << count << ", threads " << threads << ", index " << i;
    }
  }
}

TEST(ForEachIndex, AnExceptionReachesTheCallerAndTheRestIsSkipped) {
  std::atomic<int> after{0};
  EXPECT_THROW(ForEachIndex(1000, 2,
                            [&](int i) {
                              if (i == 0) throw std::runtime_error("a fall");
                              std::this_thread::sleep_for(std::chrono::milliseconds(1));
                              if (i > 500) ++after;
                            }),
               std::runtime_error);
  // The thread that threw stops the hand-out: the other, 1 ms a call, is far from index 500 then.
  EXPECT_LT(after.load(), 499);
  EXPECT_THROW(ForEachIndex(3, 0, [](int) {}), std::invalid_argument);
}

// The stop flag of a batch (RunTrialsOnThreads): once set, no call starts and the return says so.
// Would fail were the flag read only before the first call, or the return not report it.
TEST(ForEachIndex, NoCallStartsOnceStopIsSet) {
  for (int threads : {1, 2}) {
    std::atomic<bool> stop{false};
    std::atomic<int> calls{0};
    const bool finished = ForEachIndex(
        1000, threads,
        [&](int i) {
          ++calls;
          if (i == 10) stop = true;
        },
        &stop);
    EXPECT_FALSE(finished);
    // Index 10 sets the flag; each thread may have taken one more index before it read it.
    EXPECT_LE(calls.load(), 11 + threads) << threads << " threads";
    std::atomic<bool> never{false};
    EXPECT_TRUE(ForEachIndex(5, threads, [](int) {}, &never));
  }
}

}  // namespace
}  // namespace pdw
