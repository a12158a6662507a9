#include "evo/refine_batch.hpp"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>


namespace pdw {

bool QualifiesForRefinement(const Evaluation& e) {
  return e.limit_cycle.crossings >= 2 && IsFall(e.death) && !IsNumericalFailure(e.death);
}

std::vector<std::size_t> ChooseForRefinement(const std::vector<const Evaluation*>& results, int top) {
  std::vector<std::size_t> chosen;
  for (std::size_t i = 0; i < results.size(); ++i) {
    if (QualifiesForRefinement(*results[i])) chosen.push_back(i);
  }
  if (top > 0 && chosen.size() > static_cast<std::size_t>(top)) {
    // stable: of equal fitness the earlier body stays first, whatever the sort's implementation.
    std::stable_sort(chosen.begin(), chosen.end(),
                     [&](std::size_t a, std::size_t b) { return results[a]->fitness > results[b]->fitness; });
    chosen.resize(static_cast<std::size_t>(top));
    std::sort(chosen.begin(), chosen.end());
  }
  return chosen;
}

namespace {

template <class T>
void Put(std::string& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  out.append(reinterpret_cast<const char*>(&v), sizeof v);
}

template <class T>
T Get(const std::string& in, std::size_t& at) {
  if (at + sizeof(T) > in.size()) throw std::invalid_argument("refine_launch trial bytes are cut short");
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  at += sizeof v;
  return v;
}

}  // namespace

std::string EncodeRefineContext(const Config& config, const std::vector<Genome>& genomes) {
  // NOTE: raw bytes, not text: every rank runs the same binary, and the genes must arrive to the bit.
  std::string out;
  const std::string yaml = ToYaml(config);
  Put(out, static_cast<std::uint64_t>(yaml.size()));
  out += yaml;
  Put(out, static_cast<std::uint64_t>(genomes.size()));
  for (const Genome& g : genomes) Put(out, g.values);
  return out;
}

void DecodeRefineContext(const std::string& context, Config& config, std::vector<Genome>& genomes) {
  std::size_t at = 0;
  const auto n = Get<std::uint64_t>(context, at);
  if (at + n > context.size()) throw std::invalid_argument("refine_launch context is cut short");
  config = ParseConfig(context.substr(at, n), "refine_launch context");
  at += n;
  genomes.assign(Get<std::uint64_t>(context, at), Genome{});
  for (Genome& g : genomes) g.values = Get<decltype(g.values)>(context, at);
  if (at != context.size()) throw std::invalid_argument("refine_launch context is malformed");
}

std::string EncodeRefineOutcome(const RefineOutcome& o) {
  std::string out;
  Put(out, o.genome.values);
  Put(out, o.error_before);
  Put(out, o.error_after);
  Put(out, o.simulations);
  return out;
}

RefineOutcome DecodeRefineOutcome(const std::string& bytes) {
  RefineOutcome o;
  std::size_t at = 0;
  o.genome.values = Get<decltype(o.genome.values)>(bytes, at);
  o.error_before = Get<double>(bytes, at);
  o.error_after = Get<double>(bytes, at);
  o.simulations = Get<int>(bytes, at);
  if (at != bytes.size()) throw std::invalid_argument("refine_launch outcome is malformed");
  return o;
}

}  // namespace pdw
