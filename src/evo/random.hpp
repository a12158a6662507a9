#pragma once
// Counter-based random streams. Every random decision of a run draws from a stream that is a pure
// function of (run seed, generation, purpose, index), never from a shared generator, so results do
// not depend on scheduling, on the number of workers, or on where a run was resumed. Values come from
// raw 64-bit words (SplitMix64), not std distributions, which differ between standard libraries.

#include <cmath>
#include <cstdint>
#include <numbers>

namespace pdw {

enum class Purpose : std::uint64_t {
  kInitial = 1, kSelection = 2, kPairing = 3, kVariation = 4,
  kAnalysis = 5,  ///< pdw analyze's robustness estimates (src/analysis/robustness.hpp)
  kCmaesSample = 6,   ///< CMA-ES: the normal draws of sample k of a generation (evo/cmaes.hpp)
  kCmaesRestart = 7,  ///< CMA-ES: a run's initial mean (index 1) and BIPOP's regime draws (index 0)
  /// evaluation.noise: the noisy lives of an individual; generation slot the individual's id, index
  /// the sample and the kind of noise (sim/noise.hpp, NoiseStream)
  kEvaluationNoise = 8,
};

class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t generation, Purpose purpose, std::uint64_t index = 0)
      : state_(Mix(Mix(Mix(seed ^ 0x9e3779b97f4a7c15ull) ^ generation) ^ static_cast<std::uint64_t>(purpose)) ^
               Mix(index + 0x632be59bd9b4e019ull)) {}

  std::uint64_t NextBits() {
    state_ += 0x9e3779b97f4a7c15ull;
    return Mix(state_);
  }
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform() { return static_cast<double>(NextBits() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n), 0 < n < 2^53 (53 random bits scaled; exact for these n).
  std::uint64_t Below(std::uint64_t n) {
    return static_cast<std::uint64_t>(Uniform() * static_cast<double>(n));
  }
  bool Chance(double p) { return Uniform() < p; }

 private:
  static std::uint64_t Mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
};

/// A standard normal deviate from two uniforms of `rng` (Box-Muller, the cosine branch), from the
/// stream's raw bits only (no std distribution, whose algorithm differs between libraries).
inline double NormalDeviate(RandomStream& rng) {
  // 1 - U lies in (0, 1], so the logarithm is finite.
  const double u1 = 1.0 - rng.Uniform();
  const double u2 = rng.Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace pdw
