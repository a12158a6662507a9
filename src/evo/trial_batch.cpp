#include "evo/trial_batch.hpp"

#include <cassert>
#include <map>
#include <mutex>
#include <stdexcept>

#include "util/parallel_indices.hpp"

namespace pdw {
namespace {

struct Registry {
  std::mutex mutex;
  std::map<std::string, TrialFactory> factories;
  // The last function built, and what it was built from.
  std::string kind, context;
  bool built = false;
  TrialFunction function;
};

Registry& TheRegistry() {
  static Registry r;
  return r;
}

}  // namespace

void RegisterTrialKind(const std::string& kind, TrialFactory factory) {
  Registry& r = TheRegistry();
  std::lock_guard lock(r.mutex);
  r.factories[kind] = std::move(factory);
  if (r.kind == kind) r.built = false;
}

const TrialFunction& TrialFunctionFor(const std::string& kind, const std::string& context) {
  Registry& r = TheRegistry();
  TrialFactory factory;
  {
    std::lock_guard lock(r.mutex);
    if (r.built && r.kind == kind && r.context == context) return r.function;
    const auto it = r.factories.find(kind);
    if (it == r.factories.end()) throw std::invalid_argument("no trial kind '" + kind + "' is registered");
    factory = it->second;
  }
  // Built outside the lock: a factory may take seconds (it may simulate a life).
  TrialFunction f = factory(context);
  std::lock_guard lock(r.mutex);
  r.kind = kind;
  r.context = context;
  r.function = std::move(f);
  r.built = true;
  return r.function;
}

bool RunTrialsOnThreads(const TrialFunction& f, int first, int count, int threads, std::span<std::string> out,
                        const std::atomic<bool>& stop) {
  assert(count >= 0 && out.size() == static_cast<std::size_t>(count) && threads >= 1);
  return ForEachIndex(count, threads, [&](int k) { out[static_cast<std::size_t>(k)] = f(first + k); }, &stop);
}

}  // namespace pdw
