#include "analysis/parallel_indices.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace pdw {

void ForEachIndex(int count, int threads, const std::function<void(int index)>& f) {
  if (threads < 1) throw std::invalid_argument("threads = " + std::to_string(threads) + "; valid: >= 1");
  // NOTE: indices handed out one at a time, not in fixed strides: the returns of a Jacobian differ
  // in cost (a perturbed body may fall early), and a thread that is done takes the next.
  std::atomic<int> next{0};
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(threads));
  auto work = [&](int t) {
    try {
      for (int i = next++; i < count; i = next++) f(i);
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
}

}  // namespace pdw
