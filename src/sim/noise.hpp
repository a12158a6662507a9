#pragma once
// Random perturbations of a body and its world, shared by `pdw analyze`'s robustness estimates
// (walker_analysis/walker_analysis.cpp: build_errors, slope_noise) and evaluation.noise (the noisy
// lives of evolution, sim/evaluate.hpp): one draw, written once, so that what evolution was
// hardened against is what analyze measures.
//
// NOTE: evo/random.hpp is header-only and depends on nothing; sim includes it for the stream type
// only (the same include root, as pdw::analysis does), not for anything of pdw::evo.

#include <cstdint>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "evo/random.hpp"

namespace pdw {

/// `genome` built with errors: every gene that `config` evolves moved by a uniform error in
/// +-`fraction` of its search range (max - min) and clamped to that range; genes the config fixes
/// are untouched. Draws one Uniform() per evolving gene, in gene order. `fraction` in [0, 1];
/// 0 gives `genome` exactly.
Genome WithBuildErrors(const Genome& genome, const Config& config, double fraction, RandomStream& rng);

/// An incline about `slope` (unit: rad): slope + sigma_deg (unit: degree, >= 0) in radians times
/// one normal deviate of `rng` (NormalDeviate: two Uniform()s).
double VariedSlope(double slope, double sigma_deg, RandomStream& rng);

/// The kinds of evaluation.noise, each drawn from its own stream so that turning one on does not
/// change the draws of another.
enum class NoiseKind : std::uint64_t { kBuild = 0, kPush = 1, kSlope = 2 };

/// The stream of one kind of noise in sample `sample` (>= 0) of the individual `individual` (its
/// id, unique in a run, >= 0) of the run seeded `seed`: a pure function of the four, so a body's
/// noise is the same on any thread, rank, or after a resume, and differs between individuals,
/// generations (ids are never reused) and samples.
RandomStream NoiseStream(std::uint64_t seed, std::int64_t individual, int sample, NoiseKind kind);

}  // namespace pdw
