#pragma once
// What a body does on the incline: gait descriptors (duty factors, flight, double support, stride
// timing and length, slip, leg swing, spring use) and one gait class, from the StepSnapshot of every
// physics step. Pure logic, no ODE: tests feed it constructed snapshot sequences. The definitions
// and the literature they come from are in docs/gaits.md.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "sim/step_counter.hpp"

namespace pdw {

struct StepSnapshot;  // sim/snapshot.hpp; forward-declared so that evaluation.hpp stays free of Eigen

/// The gait classes, in the order the classifier tests them (docs/gaits.md, "Classes").
enum class GaitClass {
  kFall,   ///< fell (or failed numerically) before completing two strides
  kStand,  ///< moved less than one leg length down the slope in its whole life
  kSlide,  ///< the feet slip: contact points slide at half the body's speed or more
  kRoll,   ///< a wheel: feet big against the legs, legs that hardly swing, or no steps
  kSkip,   ///< each foot lands twice in turn (L R R L L ...), a flight or not between the landings
  kHop,    ///< one foot lands repeatedly while the other does not (half the strides or more)
  kBound,  ///< the feet land together (half the strides or more)
  kRun,    ///< alternating feet, a flight phase in (nearly) every stride, duty factors below 0.5
  kWalk,   ///< alternating feet, double support and no flight in most strides, duty factors >= 0.5
};
/// How many classes there are (kWalk is the last).
inline constexpr std::size_t kGaitClassCount = static_cast<std::size_t>(GaitClass::kWalk) + 1;
std::string_view ToString(GaitClass c);
/// Parses a class name; nullopt when unknown.
std::optional<GaitClass> ParseGaitClass(std::string_view name);

/// What the recorder needs of the body (from WalkerSpec, see GaitBodyOf).
struct GaitBody {
  double leg_length = 1.0;   ///< hip axis to the ground at rest, WalkerSpec::LegLength() (unit: m, > 0)
  double foot_radius = 0.0;  ///< radius of the spherical foot, 0 without feet (unit: m, >= 0)
};

/// The thresholds of the classifier, with the defaults docs/gaits.md justifies. Not a config
/// section: they define the class names, and a class must mean the same thing in every run.
struct GaitCriteria {
  /// A stride has a flight phase (or double support) when it lasts this share of the stride or
  /// more: shorter ones are contact chatter of the soft contact model (unit: 1, in [0, 1)).
  double phase_min_share = 0.02;
  /// The other foot lands "together" with this one when its touchdown is this close in phase
  /// (fraction of the stride, either side): Hildebrand's in-phase gaits (unit: 1, in (0, 0.5)).
  double together_phase = 0.2;
  /// Share of strides that must have a flight phase for `run` ("every stride", one in ten forgiven).
  double run_flight_strides = 0.9;
  /// Feet-to-leg ratio from which the body is a wheel (unit: 1): the hip then moves on a circle no
  /// larger than the foot's own.
  double roll_foot_ratio = 0.5;
  /// Swing ratio below which the legs "hardly swing": less than half of the body's advance on the
  /// ground is the legs' doing (unit: 1).
  double roll_swing_ratio = 0.5;
  /// A flight phase lifts both feet off the incline: neither touches and both are higher than this
  /// share of the leg length (unit: 1, >= 0). NOTE: a soft contact's heel strike rebounds: the
  /// compass gait's new stance foot leaves the incline by 8 micrometres for 20 ms at every strike,
  /// with the old one already swinging. That is contact chatter, not the ballistic flight of a run.
  double flight_clearance = 0.005;
  /// Walking's duty factors may fall this far below 0.5 (unit: 1, in [0, 0.5)). NOTE: a rigid-legged
  /// walker's double support is instantaneous, so its duty factors are 0.5 exactly, less the
  /// heel-strike rebounds (the compass gait's: 0.476 and 0.500).
  double walk_duty_tolerance = 0.04;
  /// Slip ratio (mean slip speed in contact / mean speed along the slope) from which it slides.
  double slide_slip_ratio = 0.5;
  /// Strides of the reference foot needed to judge a footfall pattern (and to not be a `fall`).
  int min_strides = 2;
};

/// One stride of a foot: from one of its touchdowns to the next.
struct Stride {
  double start = 0;            ///< time of the touchdown that opens it (unit: s)
  double duration = 0;         ///< (unit: s, > 0)
  double length = 0;           ///< advance of the foot's reference point along the slope (unit: m)
  double flight = 0;           ///< time in it with neither foot touching (unit: s)
  double airborne = 0;         ///< time in it with neither foot touching nor within flight_clearance (unit: s, <= flight)
  double double_support = 0;   ///< time in it with both feet touching (unit: s)
  double other_phase = -1;     ///< first touchdown of the other foot in it, as a fraction of it; -1: none
  int other_landings = 0;      ///< touchdowns of the other foot in it: 1 in an alternating gait
};

/// What a stride is, by its footfalls and phases (docs/gaits.md): running needs an airborne phase
/// (a flight phase clear of the incline); walking has double support and no flight, or passes the
/// support from foot to foot at an instant with no airborne phase (a rigid-legged walker).
enum class StrideKind { kOneFoot, kTwice, kTogether, kWalking, kRunning, kMixed };
StrideKind KindOf(const Stride& s, const GaitCriteria& c);

/// The descriptors and class of one life. Times are fractions of the life; lengths in m.
struct GaitSummary {
  GaitClass gait = GaitClass::kFall;
  int class_steps = 0;              ///< strides of the reference foot that belong to the class (0 for roll, slide, stand, fall)
  int strides = 0;                  ///< complete strides of the reference foot
  std::array<double, 2> duty_factor{};  ///< share of the life each foot (by Foot) touches the incline, in [0, 1]
  double flight_fraction = 0;       ///< share of the life with neither foot touching, in [0, 1]
  double flight_strides = 0;        ///< share of strides with a flight phase, in [0, 1] (0 without strides)
  double double_support_fraction = 0;  ///< share of the life with both feet touching, in [0, 1]
  double step_length = 0;           ///< half the mean stride length (unit: m)
  double step_frequency = 0;        ///< two steps per stride: 2 / mean stride duration (unit: Hz)
  double stride_variation = 0;      ///< coefficient of variation of the stride durations (unit: 1, >= 0)
  double foot_slip = 0;             ///< mean tangential speed of the contact points while in contact (unit: m s^-1)
  double slip_ratio = 0;            ///< foot_slip / mean speed along the slope (unit: 1; 0 when it did not move)
  double feet_to_leg = 0;           ///< foot radius / leg length (unit: 1)
  double inter_leg_amplitude = 0;   ///< sqrt(2) x the RMS of the inter-leg angle about its mean (unit: rad)
  /// leg length x inter-leg amplitude / (step length x (1 - flight fraction)): what the legs' swing
  /// accounts for of the advance per step on the ground; ~1 when legs carry the body, ~0 for a
  /// wheel; 0 without steps (unit: 1, >= 0).
  double swing_ratio = 0;
  double leg_compression_max = 0;   ///< largest compression of either leg spring (unit: m, >= 0)
  double spring_energy_share = 0;   ///< mean spring energy (legs, hip, bisecting hip spring) / mean (kinetic + spring) energy, in [0, 1]
  /// The hip's travel along the slope over the recorded life (unit: m). Not in the JSON: it is the
  /// Evaluation's `distance` already.
  double distance = 0;
};

/// Fed one StepSnapshot per physics step (the first at the start), it keeps running sums and the
/// strides of each foot, and judges them on Summary(). Its cost per step is a few comparisons and
/// additions; memory grows with the number of strides only. Not thread-safe.
class GaitRecorder {
 public:
  GaitRecorder() = default;
  explicit GaitRecorder(const GaitBody& body, const GaitCriteria& criteria = {});

  /// The next snapshot; its time must not go back. The first one only sets the start.
  void Add(const StepSnapshot& s);
  /// Descriptors and class of the life so far. `fell`: the life ended by a fall rule or a
  /// numerical failure (death reasons other than timeout and stalled).
  GaitSummary Summary(bool fell) const;

  /// Completed strides of each foot (by Foot), in time order.
  const std::array<std::vector<Stride>, 2>& strides() const { return strides_; }

 private:
  GaitBody body_;
  GaitCriteria criteria_;
  bool started_ = false;
  double t0_ = 0, t_ = 0;
  double x0_ = 0, x_ = 0;
  std::array<bool, 2> was_down_{};
  std::optional<Foot> first_touch_;
  // Running sums over the life (unit: s, or the quantity times s).
  std::array<double, 2> contact_time_{};
  double flight_time_ = 0, double_time_ = 0;
  double slip_integral_ = 0, slip_time_ = 0;
  double angle_integral_ = 0, angle_sq_integral_ = 0;
  double spring_integral_ = 0, kinetic_integral_ = 0;
  double compression_max_ = 0;
  // The stride each foot is in (open once it touched down).
  struct Open {
    bool open = false;
    Stride s;
    double x = 0;  // foot point at its touchdown
  };
  std::array<Open, 2> open_{};
  std::array<std::vector<Stride>, 2> strides_{};
};

/// Classifies from descriptors and the reference foot's strides (GaitRecorder::Summary calls it;
/// public so that tests can try criteria on their own). Sets `gait` and `class_steps`.
void Classify(GaitSummary& g, std::span<const Stride> strides, bool fell, const GaitBody& body,
              const GaitCriteria& c);

/// One gait descriptor: what other code (a MAP-Elites archive, the run format's CSV columns) picks
/// by name. Adding a descriptor is one line in GaitDescriptors().
struct GaitDescriptor {
  std::string_view name;         ///< as in JSON and CSV headers
  std::string_view unit;         ///< "1" for dimensionless
  double (*get)(const GaitSummary&);
  std::string_view description;  ///< one line
};
/// Every numeric descriptor of GaitSummary, in the order of JSON and CSV columns.
std::span<const GaitDescriptor> GaitDescriptors();
/// The descriptor called `name`, or nullptr.
const GaitDescriptor* FindGaitDescriptor(std::string_view name);

/// {"class", "class_steps", "strides", then every descriptor by name} (not `distance`).
nlohmann::json ToJson(const GaitSummary& g);
/// Inverse of ToJson (`distance` stays 0); throws nlohmann::json::exception on a malformed object.
GaitSummary GaitSummaryFromJson(const nlohmann::json& j);

}  // namespace pdw
