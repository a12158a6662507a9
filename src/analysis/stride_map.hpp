#pragma once
// The stride map: the object every analysis of a gait works on. A periodic gait is a fixed point of
// the return map to a Poincaré section (for a walker, one foot's touchdown); its stability is the
// Jacobian of that map there. This library knows nothing about bodies or ODE: it takes the map as a
// callable, so the same code is tested on maps whose answers are known in closed form (a linear map,
// the logistic map, the rimless wheel) and run on the simulated walker (docs/analysis.md).

#include <functional>
#include <optional>

#include <Eigen/Dense>

namespace pdw {

/// One return to the section: the section state x (reduced coordinates, each scaled to order 1)
/// -> the state at the next crossing, of the same size. nullopt when there is no next crossing (the
/// body fell, stalled or left the time limit). The map must be deterministic: the same x gives the
/// same bits. Callables handed to the multi-threaded estimators (robustness.hpp) must also be safe
/// to call from several threads at once.
using StrideMap = std::function<std::optional<Eigen::VectorXd>(const Eigen::VectorXd& x)>;

/// Applies `map` `k` >= 0 times. nullopt if any return fails or gives a non-finite state (a NaN
/// is a fall, not a state).
std::optional<Eigen::VectorXd> Iterate(const StrideMap& map, const Eigen::VectorXd& x, int k);

/// Per-coordinate scale of the section state: the size that counts as "1" in each coordinate. Empty
/// means all ones (the walker's reduced coordinates are already dimensionless).
using SectionScale = Eigen::VectorXd;

/// max_i |v_i| / scale_i: the largest coordinate error in units of its scale.
double ScaledMaxNorm(const Eigen::VectorXd& v, const SectionScale& scale);

/// sqrt(sum_i (v_i / scale_i)^2): the Euclidean size in units of the scale.
double ScaledNorm(const Eigen::VectorXd& v, const SectionScale& scale);

/// scale_i, or 1 when `scale` is empty. `scale` must be empty or of size > i, with every entry > 0.
double ScaleOf(const SectionScale& scale, Eigen::Index i);

}  // namespace pdw
