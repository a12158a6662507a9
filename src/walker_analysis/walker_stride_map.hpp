#pragma once
// The simulated walker's stride map (docs/analysis.md, "The walker's stride map"): from the section
// state x at a touchdown of foot A to the state at its next touchdown, by re-simulating the body in
// the project's own Simulation (the same physics, senses and death rules as every evaluation) from a
// state lifted out of x. This is the StrideMap that src/analysis/ finds fixed points of.
//
// The section is the moment foot A's lowest point reaches the incline, interpolated between the two
// time steps around it (a crossing taken at the step would move by up to a step's travel and make
// the map jump; interpolated, it is continuous). Which touchdown ends a stride is the foot sensor's
// (load held, after the foot cleared the incline), so a scuff or a bounce does not.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "analysis/stride_map.hpp"
#include "core/config.hpp"
#include "sim/simulation.hpp"
#include "walker_analysis/walker_section.hpp"

namespace pdw {

/// One touchdown of foot A during a life: its section state and time.
struct SectionCrossing {
  Eigen::VectorXd state;  ///< reduced coordinates (WalkerSection)
  double time = 0;        ///< interpolated time of the crossing (unit: s)
};

/// A push during a stride: every body's velocity changed by `dv` (slope frame, unit: m s^-1) at the
/// end of the first time step that ends `after` (unit: s, >= 0) or more after the section.
struct StridePush {
  double after = 0;
  Eigen::Vector3d dv = Eigen::Vector3d::Zero();
};

class WalkerStrideMap {
 public:
  /// Simulates `spec` from its launch under `def` and records every touchdown of foot A. Then, if
  /// there is a touchdown number `base` (0-based; negative counts from the last), takes the
  /// simulation's state there as the map's base: what x does not hold (the senses, the position on
  /// the slope) comes from it. Returns nullopt when the life has no such touchdown.
  static std::optional<WalkerStrideMap> FromLife(const WalkerSpec& spec, const SimulationDef& def, int base);

  /// Every touchdown of foot A of the life the map was made from, in order.
  const std::vector<SectionCrossing>& crossings() const { return crossings_; }
  /// The section state at the base touchdown (the simulated gait: the first guess of a fixed point).
  const Eigen::VectorXd& base_state() const { return crossings_[base_index_].state; }
  int base_index() const { return base_index_; }

  /// The next section state from `x`; nullopt if the body dies or takes longer than
  /// max_stride_time() to touch down with foot A again. Thread-safe, deterministic.
  std::optional<Eigen::VectorXd> operator()(const Eigen::VectorXd& x) const;
  /// As operator(), on the incline tilted to `slope` (unit: rad) for this one stride.
  std::optional<Eigen::VectorXd> StrideOnSlope(const Eigen::VectorXd& x, double slope) const;
  /// As operator(), with every body's velocity changed by `dv` (slope frame, unit: m s^-1) at the
  /// end of the first time step that ends `after` (unit: s, >= 0) or more after the section (a
  /// push at that phase of the stride). NOTE: the push is applied on the step grid, so `after`
  /// counts to within a time step; a push with `after` = 0 acts after the first step, and is not
  /// the same as a change of x (that is the push at the section, robustness's phase 0).
  std::optional<Eigen::VectorXd> StrideWithPush(const Eigen::VectorXd& x, double after, const Eigen::Vector3d& dv) const;
  /// The time from the section at `x` to the next (unit: s); nullopt if there is no next.
  std::optional<double> StrideTime(const Eigen::VectorXd& x) const;
  /// Foot A's next `strides` strides from the section at `x`, as the life's gait recorder reads
  /// them (sim/gait.hpp: the other foot's landings and phase, flight, double support): what an
  /// orbit's footfalls are, where the life's class says only what the life did. Fewer when the
  /// body dies or a stride takes longer than max_stride_time().
  std::vector<pdw::Stride> StridesFrom(const Eigen::VectorXd& x, int strides) const;
  /// The same map on another slope (for a continuation; the section and base are kept).
  WalkerStrideMap OnSlope(double slope) const;
  /// The same map for `spec`, a body of the same shape with other masses, springs, dampers or slope
  /// (for a continuation over a gene; the section and base are kept). Throws std::invalid_argument
  /// when `spec` changes what the section is built on: a length, a radius, the feet, the torso's
  /// size, height or spring's presence, the model options or the launch pose.
  WalkerStrideMap WithBody(const WalkerSpec& spec) const;
  /// The map as the analysis library's callable (it holds a copy of this map).
  StrideMap AsStrideMap() const;

  /// A stride longer than this is no stride (unit: s): four times the life's longest.
  double max_stride_time() const { return max_stride_time_; }
  const WalkerSection& section() const { return section_; }
  const WalkerSpec& spec() const { return spec_; }

 private:
  WalkerStrideMap(const WalkerSpec& spec, const SimulationDef& def, WalkerSection section)
      : spec_(spec), def_(def), section_(std::move(section)) {}
  /// Puts `sim` (of this map's body, on any slope) at the section state `x`: the bodies lifted out
  /// of x, everything else the base touchdown's, touchdown-aligned stepping on.
  void StartAt(Simulation& sim, const Eigen::VectorXd& x) const;
  /// One stride from `x` on `slope`, with `push` if given; its duration into `time` if not null.
  std::optional<Eigen::VectorXd> Stride(const Eigen::VectorXd& x, double slope, const std::optional<StridePush>& push,
                                        double* time) const;

  WalkerSpec spec_;
  SimulationDef def_;
  WalkerSection section_;
  SimState base_;
  OdeBodiesState base_bodies_;  // the bodies at the base crossing (for their discrete state)
  double base_x_ = 0, base_y_ = 0;
  std::vector<SectionCrossing> crossings_;
  int base_index_ = 0;
  double max_stride_time_ = 0;
};

}  // namespace pdw
