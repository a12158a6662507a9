#include "analysis/floquet.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace pdw {

Eigen::VectorXd CoordinateDirection(Eigen::Index n, Eigen::Index i) {
  assert(i >= 0 && i < n);
  return Eigen::VectorXd::Unit(n, i);
}

Floquet FloquetMultipliers(const Eigen::MatrixXd& jacobian, const std::vector<NeutralDirection>& neutral) {
  assert(jacobian.rows() == jacobian.cols() && jacobian.allFinite());
  const Eigen::Index n = jacobian.rows();
  const Eigen::Index m = static_cast<Eigen::Index>(neutral.size());
  if (m > n) throw std::invalid_argument("more neutral directions (" + std::to_string(m) +
                                         ") than section coordinates (" + std::to_string(n) + ")");
  Floquet f;
  Eigen::MatrixXd v(n, m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const NeutralDirection& d = neutral[static_cast<std::size_t>(j)];
    if (d.direction.size() != n || !(d.direction.norm() > 0) || !d.direction.allFinite())
      throw std::invalid_argument("neutral direction '" + d.name + "' must be a finite, non-zero vector of size " +
                                  std::to_string(n));
    v.col(j) = d.direction;
    const double vv = d.direction.squaredNorm();
    const Eigen::VectorXd jv = jacobian * d.direction;
    NeutralMultiplier nm{d.name, d.multiplier, d.direction.dot(jv) / vv, 0};
    nm.invariance_error = (jv - nm.measured * d.direction).norm() / std::sqrt(vv);
    f.neutral.push_back(nm);
  }

  Eigen::MatrixXd rest = jacobian;
  if (m > 0) {
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(v);
    // Dependent directions leave a (near) zero on R's diagonal.
    const Eigen::MatrixXd r = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
    for (Eigen::Index j = 0; j < m; ++j)
      if (std::abs(r(j, j)) <= 1e-10 * v.col(j).norm())
        throw std::invalid_argument("neutral direction '" + neutral[static_cast<std::size_t>(j)].name +
                                    "' depends linearly on the ones declared before it");
    const Eigen::MatrixXd q = qr.householderQ() * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd q2 = q.rightCols(n - m);
    rest = q2.transpose() * jacobian * q2;
  }

  if (rest.size() > 0) {
    Eigen::EigenSolver<Eigen::MatrixXd> eig(rest, /*computeEigenvectors=*/false);
    // NOTE: EigenSolver fails only on non-finite input or a QR iteration that does not converge; a
    // multiplier we cannot compute must not read as "stable".
    if (eig.info() != Eigen::Success) {
      f.max_abs = std::numeric_limits<double>::quiet_NaN();
      f.stable = false;
      return f;
    }
    for (Eigen::Index i = 0; i < rest.rows(); ++i) f.multipliers.push_back(eig.eigenvalues()[i]);
  }
  std::sort(f.multipliers.begin(), f.multipliers.end(), [](std::complex<double> a, std::complex<double> b) {
    if (std::abs(a) != std::abs(b)) return std::abs(a) > std::abs(b);
    if (a.real() != b.real()) return a.real() > b.real();
    return a.imag() > b.imag();
  });
  f.max_abs = f.multipliers.empty() ? 0 : std::abs(f.multipliers.front());
  f.stable = f.max_abs < 1;
  return f;
}

}  // namespace pdw
