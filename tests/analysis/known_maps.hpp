#pragma once
// Stride maps whose fixed points and multipliers are known in closed form, written once for every
// analysis test (STYLE 8): a linear map, the logistic map and McGeer's rimless wheel.

#include <cmath>
#include <numbers>
#include <optional>

#include <Eigen/Dense>

#include "analysis/stride_map.hpp"

namespace pdw::known {

/// x -> center + a (x - center): every multiplier is an eigenvalue of `a`, exactly.
inline StrideMap LinearMap(Eigen::MatrixXd a, Eigen::VectorXd center) {
  return [a = std::move(a), c = std::move(center)](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    return Eigen::VectorXd(c + a * (x - c));
  };
}

/// p b p^-1: a matrix with the spectrum of the (block) diagonal `b`.
inline Eigen::MatrixXd Similar(const Eigen::MatrixXd& b, const Eigen::MatrixXd& p) { return p * b * p.inverse(); }

/// The logistic map x -> r x (1 - x), on a 1-vector. It "falls" (nullopt) when x leaves [-1, 2],
/// so that a failing map can be tested too.
inline StrideMap LogisticMap(double r) {
  return [r](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
    if (x[0] < -1 || x[0] > 2) return std::nullopt;
    return Eigen::VectorXd::Constant(1, r * x[0] * (1 - x[0]));
  };
}
inline double LogisticFixedPoint(double r) { return 1 - 1 / r; }
inline double LogisticMultiplier(double r) { return 2 - r; }
/// The period-2 orbit, r > 3: x = (r + 1 +- sqrt((r - 3)(r + 1))) / (2 r).
inline double LogisticTwoCycle(double r, int sign) {
  return (r + 1 + sign * std::sqrt((r - 3) * (r + 1))) / (2 * r);
}
/// Its multiplier f'(x+) f'(x-) = 4 + 2 r - r^2 (flip to period 4 at r = 1 + sqrt 6).
inline double LogisticTwoCycleMultiplier(double r) { return 4 + 2 * r - r * r; }

/// McGeer's rimless wheel (docs/analysis.md derives it): `spokes` spokes of length l at half-angle
/// alpha = pi / spokes about a hub of radius of gyration rho l, on slope gamma. Section: just
/// after an impact. State (omega+, omega-): the stance spoke's rate after this impact and, as a
/// coordinate the map forgets, the rate just before it. No return (nullopt) when the wheel cannot
/// vault over the top: omega+^2 <= 2 (g/l)(1 - cos(alpha - gamma)) / (1 + rho^2).
struct RimlessWheel {
  int spokes = 8;
  double length = 1, rho = 0.3, slope = 0.08, gravity = 9.81;

  double Alpha() const { return std::numbers::pi / spokes; }
  /// The impact's rate ratio omega+/omega- = (cos 2 alpha + rho^2) / (1 + rho^2).
  double Eta() const { return (std::cos(2 * Alpha()) + rho * rho) / (1 + rho * rho); }
  /// omega-^2 - omega+^2 = 4 (g/l) sin(alpha) sin(gamma) / (1 + rho^2): the energy a stride gains.
  double Gain() const { return 4 * gravity / length * std::sin(Alpha()) * std::sin(slope) / (1 + rho * rho); }
  /// The slowest omega+ that vaults over the top.
  double VaultRate() const {
    return std::sqrt(2 * gravity / length * (1 - std::cos(Alpha() - slope)) / (1 + rho * rho));
  }
  double FixedRate() const { return Eta() * std::sqrt(Gain() / (1 - Eta() * Eta())); }
  double Multiplier() const { return Eta() * Eta(); }

  StrideMap Map() const {
    return [w = *this](const Eigen::VectorXd& x) -> std::optional<Eigen::VectorXd> {
      if (!(x[0] > w.VaultRate())) return std::nullopt;
      const double before = std::sqrt(x[0] * x[0] + w.Gain());
      return Eigen::Vector2d(w.Eta() * before, before);
    };
  }
};

}  // namespace pdw::known
