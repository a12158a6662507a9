#include "evo/evaluator.hpp"

#include <thread>
#include <unordered_map>
#include <vector>

#include "sim/evaluate.hpp"

namespace pdw {

bool EvaluatePopulation(Population& pop, const Population& known, const Config& config, int workers,
                        const std::atomic<bool>& stop, EvaluationCounts& counts) {
  counts = {};
  // Results already known, by genome hash (checked for exact equality, not only the hash).
  std::unordered_multimap<std::uint64_t, const Individual*> seen;
  for (const Individual& k : known) {
    if (k.evaluated) seen.emplace(k.genome.Hash(), &k);
  }
  std::vector<std::size_t> todo;
  std::vector<std::pair<std::size_t, std::size_t>> copies;  // (duplicate, first occurrence in pop)
  std::unordered_multimap<std::uint64_t, std::size_t> pending;
  for (std::size_t i = 0; i < pop.size(); ++i) {
    Individual& ind = pop[i];
    if (ind.evaluated) {
      ++counts.reused;
      continue;
    }
    const std::uint64_t h = ind.genome.Hash();
    const Individual* match = nullptr;
    for (auto [it, end] = seen.equal_range(h); it != end; ++it) {
      if (it->second->genome == ind.genome) match = it->second;
    }
    if (match) {
      ind.result = match->result;
      ind.evaluated = ind.reused = true;
      ++counts.reused;
      continue;
    }
    bool duplicate = false;
    for (auto [it, end] = pending.equal_range(h); it != end; ++it) {
      if (pop[it->second].genome == ind.genome) {
        copies.emplace_back(i, it->second);
        duplicate = true;
        break;
      }
    }
    if (duplicate) continue;
    pending.emplace(h, i);
    todo.push_back(i);
  }

  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t k = next++; k < todo.size() && !stop.load(); k = next++) {
      Individual& ind = pop[todo[k]];
      std::optional<Evaluation> result = EvaluateUnlessStopped(ind.genome, config, stop);
      if (!result) return;
      ind.result = *result;
      ind.evaluated = true;
    }
  };
  const int threads = std::max(1, std::min<int>(workers, static_cast<int>(todo.size())));
  if (threads == 1) {
    work();
  } else {
    std::vector<std::jthread> pool;
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
  }
  if (stop.load()) return false;
  counts.evaluated = static_cast<int>(todo.size());
  for (auto [dup, first] : copies) {
    pop[dup].result = pop[first].result;
    pop[dup].evaluated = pop[dup].reused = true;
    ++counts.reused;
  }
  return true;
}

}  // namespace pdw
