#pragma once
// Independent pieces of one job on a few threads of this process: the 2n stride returns of a
// finite-difference Jacobian, the samples of a fraction estimate (pdw::analysis), the trials of a
// batch (pdw::evo, RunTrialsOnThreads in evo/trial_batch.hpp; a generation's bodies still have
// ThreadBackend's own loop, which also reuses identical genomes), a batch judge's candidates
// (bench/search_compare). Each index writes its own slot, so what the caller assembles is the same
// bits for any number of threads. Header-only: pdw::analysis links no other pdw library.

#include <algorithm>
#include <atomic>
#include <exception>
#include <functional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace pdw {

/// Calls f(i) once for every i in [0, count), on min(threads, count) threads (threads >= 1; one: on
/// the calling thread), the indices handed out one at a time as threads become free. With `stop`,
/// no call starts once it is true, and the return is false. The first exception a call throws is
/// rethrown here once all threads have stopped; the calls not yet started are then skipped.
inline bool ForEachIndex(int count, int threads, const std::function<void(int index)>& f,
                         const std::atomic<bool>* stop = nullptr) {
  if (threads < 1) throw std::invalid_argument("threads = " + std::to_string(threads) + "; valid: >= 1");
  const auto stopped = [stop] { return stop && stop->load(); };
  // NOTE: one index at a time, not fixed strides: pieces differ in cost (a perturbed body may fall
  // early, a body may live to the timer), and a thread that is done takes the next.
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  auto work = [&](int t) {
    try {
      for (int i = next++; i < count && !stopped(); i = next++) f(i);
    } catch (...) {
      errors[static_cast<std::size_t>(t)] = std::current_exception();
      next = count;  // the others stop after the call in hand
    }
  };
  const int n = std::min(threads, count);
  if (n <= 1) {
    work(0);
  } else {
    std::vector<std::jthread> pool;
    for (int t = 0; t < n; ++t) pool.emplace_back(work, t);
  }
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
  return !stopped();
}

}  // namespace pdw
