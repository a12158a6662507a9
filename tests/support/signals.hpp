#pragma once
// Reading sampled signals in tests: the period of an oscillation (the spring tests' closed forms).

#include <cstddef>
#include <vector>

namespace pdw::testing_support {

/// Mean period of a signal sampled every `dt` from its upward zero crossings (linear interpolation
/// between samples); 0 with fewer than two crossings (unit: dt's).
inline double MeasuredPeriod(const std::vector<double>& x, double dt) {
  std::vector<double> crossings;
  for (std::size_t i = 1; i < x.size(); ++i) {
    if (x[i - 1] < 0 && x[i] >= 0) crossings.push_back((i - 1 + x[i - 1] / (x[i - 1] - x[i])) * dt);
  }
  if (crossings.size() < 2) return 0.0;
  return (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

}  // namespace pdw::testing_support
