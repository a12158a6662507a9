#pragma once
// Floquet multipliers of a periodic orbit: the eigenvalues of the Jacobian of its return map at the
// fixed point. Perturbations along an eigenvector grow by the multiplier's modulus each period, so the
// orbit is (locally, asymptotically) stable when every multiplier lies inside the unit circle.
//
// Some directions are neutral by construction and must be set apart before judging stability: a
// symmetry the reduced coordinates keep (e.g. the heading, if kept: every rotated gait is a gait too)
// gives a multiplier of exactly 1; a coordinate the map forgets (the next state does not depend on
// it) gives 0. The caller names them; the rest of the spectrum is taken on the quotient space.

#include <complex>
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace pdw {

/// A direction the caller knows to be neutral: `direction` (section coordinates, any non-zero size)
/// should be an eigenvector of the Jacobian with eigenvalue `multiplier` (1 for a symmetry, 0 for a
/// forgotten coordinate).
struct NeutralDirection {
  std::string name;            ///< e.g. "heading"; shown in JSON
  Eigen::VectorXd direction;   ///< of the section state's size
  double multiplier = 1;       ///< the declared multiplier
};

/// What the Jacobian does along a declared neutral direction v.
struct NeutralMultiplier {
  std::string name;
  double declared = 1;          ///< as declared
  double measured = 0;          ///< the Rayleigh quotient v.J v / v.v
  /// |J v - measured v| / |v|: 0 when v is an eigenvector. A large value means the declaration is
  /// wrong, and then the other multipliers are not those of the orbit either.
  double invariance_error = 0;
};

/// The multipliers. JSON (analysis_json.hpp): `floquet` {multipliers as [re, im] pairs, max_abs,
/// stable, neutral}.
struct Floquet {
  /// The eigenvalues on the complement of the neutral directions, by modulus, largest first (ties:
  /// larger real part, then larger imaginary part first, so a conjugate pair is listed +im, -im).
  std::vector<std::complex<double>> multipliers;
  double max_abs = 0;           ///< |multipliers[0]|; 0 if there are none
  bool stable = false;          ///< max_abs < 1: every non-neutral perturbation decays
  std::vector<NeutralMultiplier> neutral;  ///< one per declared direction, in the order declared
};

/// The multipliers of `jacobian` (square, finite). With neutral directions V = [v_1 .. v_m]
/// (linearly independent), an orthonormal basis [Q1 Q2] with span Q1 = span V is built; when V is
/// invariant, Q^T J Q is block triangular and the eigenvalues of Q2^T J Q2 are the others, exactly.
/// Throws std::invalid_argument if a direction has the wrong size or the directions are dependent.
Floquet FloquetMultipliers(const Eigen::MatrixXd& jacobian, const std::vector<NeutralDirection>& neutral = {});

/// The unit vector along coordinate `i` of an `n`-dimensional section state: the direction of a
/// coordinate the map forgets (multiplier 0) or of a shift symmetry (multiplier 1).
Eigen::VectorXd CoordinateDirection(Eigen::Index n, Eigen::Index i);

}  // namespace pdw
