#include "analysis/robustness.hpp"

#include <cassert>
#include <cmath>
#include <exception>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "util/parallel_indices.hpp"

namespace pdw {

bool ReturnsToOrbit(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, const Eigen::VectorXd& x,
                    const ReturnCriterion& criterion) {
  assert(!orbit.empty() && criterion.max_returns >= 1 && criterion.tolerance > 0);
  Eigen::VectorXd s = x;
  for (int i = 0; i < criterion.max_returns; ++i) {
    std::optional<Eigen::VectorXd> next = Iterate(map, s, 1);
    if (!next) return false;
    s = std::move(*next);
    for (const Eigen::VectorXd& o : orbit)
      if (ScaledMaxNorm(s - o, criterion.scale) <= criterion.tolerance) return true;
  }
  return false;
}

BisectionResult LargestPassingSize(const std::function<bool(double size)>& passes, double max_size,
                                   double resolution) {
  if (!(max_size > 0) || !std::isfinite(max_size))
    throw std::invalid_argument("bisection: max_size = " + std::to_string(max_size) + "; valid: finite and > 0");
  if (!(resolution > 0))
    throw std::invalid_argument("bisection: resolution = " + std::to_string(resolution) + "; valid: > 0");
  BisectionResult r;
  ++r.trials;
  if (passes(max_size)) {
    r.largest = max_size;
    r.smallest_failing = std::numeric_limits<double>::infinity();
    r.saturated = true;
    return r;
  }
  double lo = 0, hi = max_size;
  while (hi - lo > resolution) {
    const double mid = lo + (hi - lo) / 2;
    ++r.trials;
    (passes(mid) ? lo : hi) = mid;
  }
  r.largest = lo;
  r.smallest_failing = hi;
  return r;
}

BisectionResult LargestReturningPerturbation(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit,
                                             const Eigen::VectorXd& direction, double max_size,
                                             double resolution, const ReturnCriterion& criterion) {
  assert(!orbit.empty() && direction.size() == orbit.front().size());
  const double norm = ScaledNorm(direction, criterion.scale);
  if (!(norm > 0) || !std::isfinite(norm))
    throw std::invalid_argument("perturbation direction must be finite and non-zero");
  const Eigen::VectorXd u = direction / norm;
  return LargestPassingSize(
      [&](double s) { return ReturnsToOrbit(map, orbit, Eigen::VectorXd(orbit.front() + s * u), criterion); },
      max_size, resolution);
}

FractionEstimate EstimateFraction(const std::function<bool(RandomStream& rng, int index)>& trial, int samples,
                                  std::uint64_t seed, std::uint64_t stream, int threads) {
  if (samples < 1) throw std::invalid_argument("samples = " + std::to_string(samples) + "; valid: >= 1");
  if (threads < 1) throw std::invalid_argument("threads = " + std::to_string(threads) + "; valid: >= 1");
  // NOTE: chars, not vector<bool>: threads write neighbouring outcomes, and vector<bool> packs them
  // into shared words.
  std::vector<char> passed(static_cast<std::size_t>(samples), 0);
  ForEachIndex(samples, threads, [&](int i) {
    RandomStream rng(seed, stream, Purpose::kAnalysis, static_cast<std::uint64_t>(i));
    passed[static_cast<std::size_t>(i)] = trial(rng, i) ? 1 : 0;
  });
  return FractionOf(std::vector<bool>(passed.begin(), passed.end()));
}

FractionEstimate FractionOf(const std::vector<bool>& outcomes) {
  assert(!outcomes.empty());
  FractionEstimate f;
  f.samples = static_cast<int>(outcomes.size());
  f.outcomes = outcomes;
  for (bool p : outcomes) f.passed += p ? 1 : 0;
  f.fraction = static_cast<double>(f.passed) / f.samples;
  f.standard_error = std::sqrt(f.fraction * (1 - f.fraction) / f.samples);
  return f;
}

Eigen::VectorXd RandomUnitVector(Eigen::Index n, RandomStream& rng) {
  assert(n >= 1);
  Eigen::VectorXd v(n);
  do {
    for (Eigen::Index i = 0; i < n; i += 2) {
      // Box-Muller; 1 - U is in (0, 1], so the logarithm is finite.
      const double r = std::sqrt(-2 * std::log(1 - rng.Uniform()));
      const double a = 2 * std::numbers::pi * rng.Uniform();
      v[i] = r * std::cos(a);
      if (i + 1 < n) v[i + 1] = r * std::sin(a);
    }
  } while (!(v.norm() > 0));  // all zeros has probability ~0, but must not divide by it
  return v / v.norm();
}

FractionEstimate BasinEstimate(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, double size,
                               int samples, std::uint64_t seed, const ReturnCriterion& criterion, int threads) {
  assert(!orbit.empty());
  if (!(size >= 0) || !std::isfinite(size))
    throw std::invalid_argument("basin: size = " + std::to_string(size) + "; valid: finite and >= 0");
  return EstimateFraction([&](RandomStream& rng, int) { return BasinTrial(map, orbit, size, criterion, rng); },
                          samples, seed, kBasinStream, threads);
}

bool BasinTrial(const StrideMap& map, const std::vector<Eigen::VectorXd>& orbit, double size,
                const ReturnCriterion& criterion, RandomStream& rng) {
  assert(!orbit.empty());
  const Eigen::Index n = orbit.front().size();
  Eigen::VectorXd u = RandomUnitVector(n, rng);
  for (Eigen::Index i = 0; i < n; ++i) u[i] *= ScaleOf(criterion.scale, i);
  return ReturnsToOrbit(map, orbit, Eigen::VectorXd(orbit.front() + size * u), criterion);
}

}  // namespace pdw
