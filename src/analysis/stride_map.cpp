#include "analysis/stride_map.hpp"

#include <cassert>
#include <cmath>

namespace pdw {

std::optional<Eigen::VectorXd> Iterate(const StrideMap& map, const Eigen::VectorXd& x, int k) {
  assert(k >= 0);
  Eigen::VectorXd state = x;
  for (int i = 0; i < k; ++i) {
    std::optional<Eigen::VectorXd> next = map(state);
    if (!next || !next->allFinite()) return std::nullopt;
    assert(next->size() == x.size() && "a stride map keeps the size of the section state");
    state = std::move(*next);
  }
  return state;
}

double ScaleOf(const SectionScale& scale, Eigen::Index i) {
  if (scale.size() == 0) return 1.0;
  assert(i < scale.size() && scale[i] > 0);
  return scale[i];
}

double ScaledMaxNorm(const Eigen::VectorXd& v, const SectionScale& scale) {
  double m = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) m = std::max(m, std::abs(v[i]) / ScaleOf(scale, i));
  return m;
}

double ScaledNorm(const Eigen::VectorXd& v, const SectionScale& scale) {
  double s = 0;
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    const double c = v[i] / ScaleOf(scale, i);
    s += c * c;
  }
  return std::sqrt(s);
}

}  // namespace pdw
