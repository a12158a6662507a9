#include "sim/limit_cycle.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace pdw {

namespace {
constexpr std::array<int, 3> kPeriods = {1, 2, 4};

double Distance(const SectionState& a, const SectionState& b) {
  double d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d);
}
}  // namespace

SectionState SectionOf(const StepSnapshot& s, double l, double gravity) {
  const double g = std::max(gravity, 1e-9);
  const double rate = std::sqrt(g / l);
  const Eigen::Vector3d lateral = s.torso.rotation * Eigen::Vector3d::UnitY();
  return {s.hip.z() / l, s.hip_velocity.x() / std::sqrt(g * l), s.inter_leg_angle,
          s.inter_leg_rate / rate, std::asin(std::clamp(lateral.z(), -1.0, 1.0)),
          s.torso_angular_velocity.x() / rate};
}

double PeriodError(const LimitCycle& c) {
  for (std::size_t i = 0; i < kPeriods.size(); ++i) {
    if (kPeriods[i] == c.period) return c.return_error[i];
  }
  return -1.0;
}

LimitCycle AnalyzeLimitCycle(const std::vector<SectionState>& s, double tolerance) {
  LimitCycle c;
  c.crossings = static_cast<int>(s.size());
  const int n = c.crossings;
  const int from = n / 2;  // the later half: past the transient
  int best = -1;
  for (std::size_t i = 0; i < kPeriods.size(); ++i) {
    const int p = kPeriods[i];
    // At least two returns of this period within the later half.
    if (n - from < p + 2) {
      c.return_error[i] = -1.0;
      continue;
    }
    double sum = 0;
    int count = 0;
    for (int k = from; k + p < n; ++k, ++count) sum += Distance(s[k + p], s[k]);
    c.return_error[i] = sum / count;
    if (best < 0 || c.return_error[i] < c.return_error[best]) best = static_cast<int>(i);
  }
  if (best < 0) return c;
  // The shortest period within tolerance: a period-1 cycle is also period 2 and 4.
  for (std::size_t i = 0; i < kPeriods.size(); ++i) {
    if (c.return_error[i] >= 0 && c.return_error[i] <= tolerance) {
      c.period = kPeriods[i];
      c.periodic = true;
      return c;
    }
  }
  c.period = kPeriods[best];
  return c;
}

double ContractionOf(const std::vector<SectionState>& s, int period, double floor) {
  if (period <= 0) return -1.0;
  const int n = static_cast<int>(s.size());
  // The fit: ln d_k = a + b k over the later half, until the returns reach rounding.
  double sk = 0, sy = 0, skk = 0, sky = 0;
  int count = 0;
  bool on_cycle = false;
  for (int k = n / 2; k + period < n; ++k) {
    const double d = Distance(s[k + period], s[k]);
    // NOTE: a stable cycle's returns end at rounding, where they stop shrinking; fitted on, they
    // would read as a contraction of 1. The fit ends at the first return below the floor.
    if (!(d > floor)) {
      on_cycle = true;
      break;
    }
    const double y = std::log(d);
    sk += k;
    sy += y;
    skk += static_cast<double>(k) * k;
    sky += k * y;
    ++count;
  }
  // Returns that reached rounding within one or two strides: on the cycle, nothing left to contract.
  if (on_cycle && count < 2) return 0.0;
  if (!on_cycle && count < 4) return -1.0;
  const double slope = (count * sky - sk * sy) / (count * skk - sk * sk);
  return std::exp(slope);
}

nlohmann::json ToJson(const LimitCycle& c) {
  nlohmann::json j = {{"crossings", c.crossings},
                      {"period", c.period},
                      {"return_error", {c.return_error[0], c.return_error[1], c.return_error[2]}},
                      {"periodic", c.periodic}};
  if (c.contraction >= 0) j["contraction"] = c.contraction;
  return j;
}

LimitCycle LimitCycleFromJson(const nlohmann::json& j) {
  LimitCycle c;
  c.crossings = j.at("crossings").get<int>();
  c.period = j.at("period").get<int>();
  for (int i = 0; i < 3; ++i) c.return_error[i] = j.at("return_error").at(i).get<double>();
  c.periodic = j.at("periodic").get<bool>();
  if (j.contains("contraction")) c.contraction = j.at("contraction").get<double>();
  return c;
}

}  // namespace pdw
