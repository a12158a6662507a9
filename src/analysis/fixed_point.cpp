#include "analysis/fixed_point.hpp"

#include <cassert>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "util/parallel_indices.hpp"

namespace pdw {

namespace {

[[noreturn]] void Reject(const char* field, double value, const char* range) {
  throw std::invalid_argument(std::string("NewtonOptions.") + field + " = " + std::to_string(value) +
                              " is out of range; valid: " + range);
}

// F^k(x) - x, or nullopt if the map fails on the way.
std::optional<Eigen::VectorXd> Displacement(const StrideMap& map, const Eigen::VectorXd& x, int k, int& evals) {
  evals += k;
  std::optional<Eigen::VectorXd> fx = Iterate(map, x, k);
  if (!fx) return std::nullopt;
  return Eigen::VectorXd(*fx - x);
}

}  // namespace

void Validate(const NewtonOptions& o, Eigen::Index dimension) {
  if (o.period < 1) Reject("period", o.period, ">= 1");
  if (!(o.tolerance > 0)) Reject("tolerance", o.tolerance, "> 0");
  if (o.max_iterations < 1) Reject("max_iterations", o.max_iterations, ">= 1");
  if (o.max_halvings < 0) Reject("max_halvings", o.max_halvings, ">= 0");
  if (o.threads < 1) Reject("threads", o.threads, ">= 1");
  if (!(o.relative_step > 0 && o.relative_step < 1)) Reject("relative_step", o.relative_step, "(0, 1)");
  if (!(o.rank_tolerance > 0 && o.rank_tolerance < 1)) Reject("rank_tolerance", o.rank_tolerance, "(0, 1)");
  if (o.scale.size() != 0 && o.scale.size() != dimension)
    Reject("scale size", static_cast<double>(o.scale.size()), "0 or the section state's size");
  for (Eigen::Index i = 0; i < o.scale.size(); ++i)
    if (!(o.scale[i] > 0 && std::isfinite(o.scale[i]))) Reject("scale entry", o.scale[i], "finite and > 0");
}

std::optional<Eigen::MatrixXd> FiniteDifferenceJacobian(const StrideMap& map, const Eigen::VectorXd& x,
                                                        const Eigen::VectorXd& f0, int k,
                                                        const NewtonOptions& options, int* map_evaluations) {
  const Eigen::Index n = x.size();
  // The 2n returns are independent: computed first, on options.threads threads, each into its own
  // slot, then assembled in order, so the matrix is the same bits for any number of threads.
  std::vector<Eigen::VectorXd> probe(static_cast<std::size_t>(2 * n), x);
  std::vector<std::optional<Eigen::VectorXd>> image(probe.size());
  for (Eigen::Index j = 0; j < n; ++j) {
    const double h = options.relative_step * std::max(std::abs(x[j]), ScaleOf(options.scale, j));
    probe[static_cast<std::size_t>(2 * j)][j] += h;
    probe[static_cast<std::size_t>(2 * j + 1)][j] -= h;
  }
  ForEachIndex(static_cast<int>(probe.size()), options.threads,
               [&](int i) { image[static_cast<std::size_t>(i)] = Iterate(map, probe[static_cast<std::size_t>(i)], k); });
  if (map_evaluations) *map_evaluations += static_cast<int>(2 * n) * k;
  Eigen::MatrixXd jac(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    const Eigen::VectorXd &xp = probe[static_cast<std::size_t>(2 * j)], &xm = probe[static_cast<std::size_t>(2 * j + 1)];
    const std::optional<Eigen::VectorXd>&fp = image[static_cast<std::size_t>(2 * j)],
                                        &fm = image[static_cast<std::size_t>(2 * j + 1)];
    // NOTE: divide by the steps actually taken (xp[j] - x[j] is h rounded), not by h.
    if (fp && fm) {
      jac.col(j) = (*fp - *fm) / (xp[j] - xm[j]);
    } else if (fp) {  // the body falls on one side: a one-sided difference, O(h) instead of O(h^2)
      jac.col(j) = (*fp - f0) / (xp[j] - x[j]);
    } else if (fm) {
      jac.col(j) = (f0 - *fm) / (x[j] - xm[j]);
    } else {
      return std::nullopt;
    }
  }
  return jac;
}

FixedPoint FindFixedPoint(const StrideMap& map, const Eigen::VectorXd& guess, const NewtonOptions& options) {
  Validate(options, guess.size());
  const int k = options.period;
  const Eigen::Index n = guess.size();
  const SectionScale& scale = options.scale;
  FixedPoint result;
  result.period = k;
  result.state = guess;
  result.residual = std::numeric_limits<double>::infinity();

  std::optional<Eigen::VectorXd> g = Displacement(map, guess, k, result.map_evaluations);
  if (!g) {
    result.failure = "map_failed";
    return result;
  }
  // Work in scaled coordinates z = D^-1 x, so that the rank test and the minimal-norm step treat
  // every coordinate alike whatever its unit.
  Eigen::VectorXd d = Eigen::VectorXd::Ones(n);
  for (Eigen::Index i = 0; i < n; ++i) d[i] = ScaleOf(scale, i);

  Eigen::VectorXd x = guess;
  result.residual = ScaledMaxNorm(*g, scale);
  while (result.residual > options.tolerance) {
    if (result.iterations == options.max_iterations) {
      result.failure = "max_iterations";
      break;
    }
    const std::optional<Eigen::MatrixXd> jac =
        FiniteDifferenceJacobian(map, x, Eigen::VectorXd(x + *g), k, options, &result.map_evaluations);
    if (!jac) {
      result.failure = "jacobian_failed";
      break;
    }
    // (DF^k - I) dx = -g, scaled: D^-1 (DF^k - I) D dz = -D^-1 g.
    const Eigen::MatrixXd a = d.asDiagonal().inverse() * (*jac - Eigen::MatrixXd::Identity(n, n)) * d.asDiagonal();
    // NOTE: a complete orthogonal decomposition, not LU: with a symmetry the walker's reduced
    // coordinates keep, DF^k has a multiplier at 1 and this matrix is singular; its minimal-norm
    // solution steps across the family of fixed points instead of along it.
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> cod;
    cod.setThreshold(options.rank_tolerance);
    cod.compute(a);
    const Eigen::VectorXd dx = d.asDiagonal() * cod.solve(Eigen::VectorXd(-(d.asDiagonal().inverse() * *g)));

    // Backtracking: accept the first step length 1, 1/2, 1/4 ... whose residual (Euclidean, scaled:
    // smooth, unlike the max norm) falls by Armijo's sufficient decrease; a fall counts as no decrease.
    const double size0 = ScaledNorm(*g, scale);
    double lambda = 1;
    bool accepted = false;
    for (int h = 0; h <= options.max_halvings; ++h, lambda /= 2) {
      const Eigen::VectorXd trial = x + lambda * dx;
      std::optional<Eigen::VectorXd> gt = Displacement(map, trial, k, result.map_evaluations);
      if (gt && ScaledNorm(*gt, scale) <= (1 - 1e-4 * lambda) * size0) {
        x = trial;
        g = std::move(gt);
        accepted = true;
        break;
      }
    }
    if (!accepted) {
      result.failure = "line_search_failed";
      break;
    }
    ++result.iterations;
    result.residual = ScaledMaxNorm(*g, scale);
  }
  result.state = x;
  if (result.residual > options.tolerance) return result;

  // The least period: a period-1 orbit also solves F^2(x) = x.
  result.converged = true;
  result.failure.clear();
  for (int p = 1; p < k; ++p) {
    if (k % p != 0) continue;
    std::optional<Eigen::VectorXd> gp = Displacement(map, x, p, result.map_evaluations);
    if (gp && ScaledMaxNorm(*gp, scale) <= options.tolerance) {
      result.period = p;
      g = std::move(gp);
      result.residual = ScaledMaxNorm(*g, scale);
      break;
    }
  }
  const std::optional<Eigen::MatrixXd> jac = FiniteDifferenceJacobian(
      map, x, Eigen::VectorXd(x + *g), result.period, options, &result.map_evaluations);
  if (jac) result.jacobian = *jac;
  // The rest of the orbit (its first point is x itself).
  Eigen::VectorXd s = x;
  result.orbit.push_back(s);
  for (int j = 1; j < result.period; ++j) {
    std::optional<Eigen::VectorXd> next = Iterate(map, s, 1);
    ++result.map_evaluations;
    assert(next && "a converged orbit returns");
    s = *next;
    result.orbit.push_back(s);
  }
  return result;
}

}  // namespace pdw
