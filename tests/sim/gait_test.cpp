#include "sim/gait.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/evaluate.hpp"
#include "sim/evaluation.hpp"
#include "sim/sim_fixtures.hpp"
#include "sim/snapshot.hpp"

namespace pdw {
namespace {

using testing_support::ReferenceConfig;
using testing_support::ReferenceGenome;
using testing_support::RunnerConfig;
using testing_support::SourcePath;

constexpr double kDt = 0.001;  // (unit: s) as the simulation's default step

/// A constructed gait: each foot touches the incline for a share `duty` of every stride of
/// duration `period`, starting at phase `onset` (fraction of the stride). The torso moves at
/// `speed`; the feet's reference points move with it (so a stride is speed x period long); the
/// inter-leg angle swings sinusoidally with `amplitude` once per stride.
struct Pattern {
  double period = 1.0;                 // (unit: s)
  std::array<double, 2> duty = {0.6, 0.6};
  std::array<double, 2> onset = {0.0, 0.5};
  std::array<bool, 2> steps = {true, true};  // false: the foot never touches
  std::array<double, 2> second_onset = {-1, -1};  // >= 0: the foot lands a second time a stride, here
  double speed = 1.0;                  // (unit: m/s)
  double amplitude = 0.5;              // (unit: rad)
  double slip = 0.0;                   // slip speed of a foot in contact (unit: m/s)
  double duration = 10.0;              // (unit: s)
  double kinetic = 3.0, springs = 1.0; // energies (unit: J)
  double compression = 0.01;           // peak leg compression, reached at mid-stance (unit: m)
  double swing_height = 0.05;          // height of a foot off the incline (unit: m)
};

bool InStance(const Pattern& p, int f, double t) {
  if (!p.steps[f]) return false;
  const auto from = [&](double onset) {
    double phase = std::fmod(t / p.period - onset, 1.0);
    return phase < 0 ? phase + 1.0 : phase;
  };
  return from(p.onset[f]) < p.duty[f] || (p.second_onset[f] >= 0 && from(p.second_onset[f]) < p.duty[f]);
}

StepSnapshot SnapshotAt(const Pattern& p, double t) {
  StepSnapshot s;
  s.time = t;
  s.hip = Eigen::Vector3d(p.speed * t, 0, 0.8);
  s.torso.rotation = Eigen::Quaterniond::Identity();
  for (int f = 0; f < 2; ++f) {
    FootSnapshot& foot = s.feet[f];
    foot.in_contact = InStance(p, f, t);
    foot.down = foot.in_contact;
    foot.height = foot.in_contact ? 0.0 : p.swing_height;
    foot.point = Eigen::Vector3d(p.speed * t, f == 0 ? 0.1 : -0.1, 0.0);
    foot.slip_speed = foot.in_contact ? p.slip : 0.0;
    foot.leg_extension = foot.in_contact ? -p.compression : 0.0;
  }
  s.inter_leg_angle = p.amplitude * std::sin(2 * std::numbers::pi * t / p.period);
  s.energy.kinetic = p.kinetic;
  s.leg_spring_energy = 0.5 * p.springs;
  s.hip_spring_energy = 0.5 * p.springs;
  return s;
}

/// A leg of 1 m with small feet unless told otherwise.
GaitRecorder Record(const Pattern& p, GaitBody body = {1.0, 0.1}) {
  GaitRecorder r(body);
  const long long n = std::llround(p.duration / kDt);
  for (long long i = 0; i <= n; ++i) r.Add(SnapshotAt(p, i * kDt));
  return r;
}

GaitSummary Summarise(const Pattern& p, bool fell = false, GaitBody body = {1.0, 0.1}) {
  return Record(p, body).Summary(fell);
}

Pattern Walking() { return {}; }
Pattern Running() {
  Pattern p;
  p.duty = {0.35, 0.35};
  return p;
}

// --- Descriptors ------------------------------------------------------------------------------

TEST(GaitDescriptors, DutyFactorsFlightAndDoubleSupportAreTimeShares) {
  Pattern p = Walking();
  p.duty = {0.6, 0.55};  // different feet, so that taking the other foot's is caught
  const GaitSummary g = Summarise(p);
  // One sample of 1 ms per boundary either way: tolerance 2 ms over 10 s.
  EXPECT_NEAR(g.duty_factor[0], 0.6, 2e-3);
  EXPECT_NEAR(g.duty_factor[1], 0.55, 2e-3);
  // Left [0, 0.6), right [0.5, 1.05): both on [0.5, 0.6) and [0, 0.05); neither never.
  EXPECT_NEAR(g.double_support_fraction, 0.15, 2e-3);
  EXPECT_NEAR(g.flight_fraction, 0.0, 1e-12);
  // The four shares of the life add up: single left + single right + double + flight = 1.
  EXPECT_NEAR(g.duty_factor[0] + g.duty_factor[1] - g.double_support_fraction + g.flight_fraction, 1.0, 1e-9);

  const GaitSummary r = Summarise(Running());
  EXPECT_NEAR(r.flight_fraction, 0.3, 2e-3);  // [0.35, 0.5) and [0.85, 1)
  EXPECT_NEAR(r.double_support_fraction, 0.0, 1e-12);
  EXPECT_NEAR(r.flight_strides, 1.0, 1e-12);
  EXPECT_NEAR(Summarise(Walking()).flight_strides, 0.0, 1e-12);
}

TEST(GaitDescriptors, StepLengthFrequencyAndVariationFollowTheStrides) {
  Pattern p = Walking();
  p.period = 0.8;
  p.speed = 1.25;  // stride 1 m, step 0.5 m
  p.duration = 10.1;
  const GaitSummary g = Summarise(p);
  EXPECT_NEAR(g.step_length, 0.5, 2e-3);
  EXPECT_NEAR(g.step_frequency, 2.0 / 0.8, 1e-2);
  EXPECT_NEAR(g.stride_variation, 0.0, 2e-3);
  // Both feet start in stance, so neither has touched down at t = 0. The right foot then lands at
  // 0.4 + 0.8 k s (13 times up to 10.1 s: 12 strides), the left at 0.8 k (12 times: 11 strides);
  // the foot with more strides is the reference.
  EXPECT_EQ(g.strides, 12);

  // Strides alternating 0.8 s and 1.2 s. The right foot lands 0.3 s into each, so its strides
  // alternate too; it has the more strides (19: ten of 0.8 s, nine of 1.2 s): mean 18.8/19 s,
  // population standard deviation 0.1997 s, CV 0.2018.
  GaitRecorder r({1.0, 0.1});
  double t = 0;
  for (int k = 0; k < 20; ++k) {
    const double T = k % 2 ? 1.2 : 0.8;
    Pattern one = Walking();
    one.period = T;
    one.onset = {0.0, 0.3 / T};
    for (double u = 0; u < T - 1e-9; u += kDt) {
      StepSnapshot s = SnapshotAt(one, u);
      s.time = t + u;
      s.hip.x() = s.time;
      for (auto& foot : s.feet) foot.point.x() = s.time;
      r.Add(s);
    }
    t += T;
  }
  const GaitSummary v = r.Summary(false);
  EXPECT_EQ(v.strides, 19);
  EXPECT_NEAR(v.stride_variation, 0.2018, 2e-3);
  EXPECT_NEAR(v.step_frequency, 2.0 * 19 / 18.8, 1e-2);
}

TEST(GaitDescriptors, SlipSwingSpringsAndCompression) {
  Pattern p = Walking();
  p.slip = 0.2;
  p.amplitude = 0.4;
  p.kinetic = 3.0;
  p.springs = 1.0;
  p.compression = 0.02;
  const GaitSummary g = Summarise(p, false, {0.9, 0.3});
  EXPECT_NEAR(g.foot_slip, 0.2, 1e-9);      // mean over contact time only, not over the life
  EXPECT_NEAR(g.slip_ratio, 0.2, 1e-3);     // against 1 m/s along the slope
  EXPECT_NEAR(g.inter_leg_amplitude, 0.4, 1e-3);  // sqrt(2) RMS of a sinusoid is its amplitude
  EXPECT_NEAR(g.spring_energy_share, 0.25, 1e-9);
  EXPECT_NEAR(g.leg_compression_max, 0.02, 1e-12);
  EXPECT_NEAR(g.feet_to_leg, 0.3 / 0.9, 1e-12);
  // 0.9 m x 0.4 rad of swing against 0.5 m steps on the ground.
  EXPECT_NEAR(g.swing_ratio, 0.9 * 0.4 / 0.5, 5e-3);
  // A run's flight carries part of each step: the swing is set against the ground part only.
  Pattern r = Running();
  r.amplitude = 0.35;
  EXPECT_NEAR(Summarise(r).swing_ratio, 0.35 / (0.5 * 0.7), 5e-3);
}

TEST(GaitDescriptors, AStrideKnowsWhereTheOtherFootLanded) {
  const GaitRecorder r = Record(Walking());
  ASSERT_GE(r.strides()[0].size(), 5u);
  for (const Stride& s : r.strides()[0]) EXPECT_NEAR(s.other_phase, 0.5, 2e-3);
  for (const Stride& s : r.strides()[1]) EXPECT_NEAR(s.other_phase, 0.5, 2e-3);
  Pattern b = Walking();
  b.onset = {0.0, 0.05};
  const GaitRecorder together = Record(b);
  for (const Stride& s : together.strides()[0]) EXPECT_NEAR(s.other_phase, 0.05, 2e-3);
}

// --- Classes: each test below fails if its class's criterion is dropped or inverted ----------

TEST(GaitClass, AlternatingWithDoubleSupportAndNoFlightIsWalk) {
  const GaitSummary g = Summarise(Walking());
  EXPECT_EQ(g.gait, GaitClass::kWalk);
  EXPECT_EQ(g.class_steps, g.strides);
  EXPECT_GT(g.strides, 5);
}

TEST(GaitClass, FlightInEveryStrideWithDutyBelowHalfIsRun) {
  const GaitSummary g = Summarise(Running());
  EXPECT_EQ(g.gait, GaitClass::kRun);
  EXPECT_EQ(g.class_steps, g.strides);
}

TEST(GaitClass, AGaitWithFlightInOnlySomeStridesIsNotACleanRun) {
  // Every other stride has a flight phase, the rest double support: duty factors ~0.5.
  GaitRecorder r({1.0, 0.1});
  double t = 0;
  for (int k = 0; k < 12; ++k) {
    Pattern one = k % 2 ? Running() : Walking();
    for (double u = 0; u < 1.0 - 1e-9; u += kDt) {
      StepSnapshot s = SnapshotAt(one, u);
      s.time = t + u;
      s.hip.x() = s.time;
      for (auto& foot : s.feet) foot.point.x() = s.time;
      r.Add(s);
    }
    t += 1.0;
  }
  const GaitSummary g = r.Summary(false);
  EXPECT_NE(g.gait, GaitClass::kRun);
  EXPECT_LT(g.class_steps, g.strides);  // only the strides that fit the class are credited
}

TEST(GaitClass, FeetLandingTogetherIsBound) {
  Pattern p = Running();
  p.onset = {0.0, 0.05};  // the right foot lands 5% of a stride after the left
  const GaitSummary g = Summarise(p);
  EXPECT_EQ(g.gait, GaitClass::kBound);
  EXPECT_EQ(g.class_steps, g.strides);
  p.onset = {0.0, 0.95};  // or just before it
  EXPECT_EQ(Summarise(p).gait, GaitClass::kBound);
  p.onset = {0.0, 0.3};   // well apart: an (uneven) alternating gait
  EXPECT_NE(Summarise(p).gait, GaitClass::kBound);
}

TEST(GaitClass, OneFootLandingRepeatedlyIsHop) {
  Pattern p = Running();
  p.steps = {false, true};  // the right foot only: the left is never on the incline
  const GaitSummary g = Summarise(p);
  EXPECT_EQ(g.gait, GaitClass::kHop);
  EXPECT_EQ(g.class_steps, g.strides);
  EXPECT_GT(g.strides, 5);  // the reference foot is the one that steps, not the first in the list
}

TEST(GaitClass, EachFootLandingTwiceInTurnIsSkip) {
  // L R R L L R R ...: every landing after a flight, the duty factors 0.2. Before the class `skip`
  // this was `hop` (half the strides one-foot) or, a stride less of them, `run` by the irregular-gait
  // rule: session 14's certified "runner" skipped so (docs/search.md).
  Pattern p = Running();
  p.duty = {0.1, 0.1};
  p.onset = {0.0, 0.5};
  p.second_onset = {0.25, 0.75};
  const GaitSummary g = Summarise(p);
  EXPECT_EQ(g.gait, GaitClass::kSkip);
  EXPECT_EQ(g.class_steps, g.strides);
  EXPECT_GT(g.strides, 10);
  // A gallop whose lead changes every cycle (L R, flight, R L, flight, ...) has the same footfalls.
  p.onset = {0.0, 0.1};
  p.second_onset = {0.6, 0.5};
  EXPECT_EQ(Summarise(p).gait, GaitClass::kSkip);
  // The other foot landing once a stride is no skip, however uneven: a run, or a bound.
  p.second_onset = {-1, -1};
  EXPECT_EQ(Summarise(p).gait, GaitClass::kBound);
  p.onset = {0.0, 0.4};
  EXPECT_EQ(Summarise(p).gait, GaitClass::kRun);
}

TEST(GaitClass, BigFeetOrLegsThatHardlySwingAreRoll) {
  // A clean walking pattern on feet 0.6 of the leg: a wheel, and no steps credited.
  GaitSummary g = Summarise(Walking(), false, {1.0, 0.6});
  EXPECT_EQ(g.gait, GaitClass::kRoll);
  EXPECT_EQ(g.class_steps, 0);
  EXPECT_EQ(Summarise(Walking(), false, {1.0, 0.4}).gait, GaitClass::kWalk);
  // Small feet, but the legs swing 0.1 rad for 0.5 m steps: the swing explains 20% of the advance.
  Pattern p = Walking();
  p.amplitude = 0.1;
  g = Summarise(p);
  EXPECT_EQ(g.gait, GaitClass::kRoll);
  EXPECT_EQ(g.class_steps, 0);
  // The same small swing with proportionally short steps is a (small) walk: the ratio decides.
  p.speed = 0.2;
  p.duration = 20.0;  // 4 m, more than a leg length
  EXPECT_EQ(Summarise(p).gait, GaitClass::kWalk);
  // Both feet always on the incline, no touchdowns, no slip: it moved as a wheel.
  Pattern w = Walking();
  w.duty = {1.0, 1.0};
  EXPECT_EQ(Summarise(w).gait, GaitClass::kRoll);
}

TEST(GaitClass, FeetSlidingAtHalfTheSpeedOrMoreIsSlide) {
  Pattern p = Walking();
  p.slip = 0.6;  // m/s, at 1 m/s along the slope
  GaitSummary g = Summarise(p);
  EXPECT_EQ(g.gait, GaitClass::kSlide);
  EXPECT_EQ(g.class_steps, 0);
  p.slip = 0.3;
  EXPECT_EQ(Summarise(p).gait, GaitClass::kWalk);
  // Slide is tested before roll: a wheel that skids slides.
  p.slip = 0.6;
  EXPECT_EQ(Summarise(p, false, {1.0, 0.8}).gait, GaitClass::kSlide);
}

TEST(GaitClass, LessThanALegLengthInALifeIsStand) {
  Pattern p = Walking();
  p.speed = 0.09;  // 0.9 m in 10 s on a 1 m leg: stepping in place
  GaitSummary g = Summarise(p);
  EXPECT_EQ(g.gait, GaitClass::kStand);
  EXPECT_EQ(g.class_steps, 0);
  p.speed = 0.11;  // 1.1 m
  p.amplitude = 0.1;  // with steps to match: 0.055 m
  EXPECT_EQ(Summarise(p).gait, GaitClass::kWalk);
}

TEST(GaitClass, FallingBeforeTwoStridesIsFallButAWalkThatEndsInAFallIsAWalk) {
  Pattern p = Walking();
  p.duration = 1.7;  // one complete stride of the left foot
  EXPECT_EQ(Summarise(p, true, {0.5, 0.05}).gait, GaitClass::kFall);
  EXPECT_NE(Summarise(p, false, {0.5, 0.05}).gait, GaitClass::kFall);
  const GaitSummary g = Summarise(Walking(), true);
  EXPECT_EQ(g.gait, GaitClass::kWalk);
  EXPECT_EQ(g.class_steps, g.strides);
}

TEST(GaitClass, NoSnapshotsAfterTheStartIsAStandOrAFall) {
  GaitRecorder r({1.0, 0.0});
  r.Add(SnapshotAt(Walking(), 0.0));
  EXPECT_EQ(r.Summary(false).gait, GaitClass::kStand);
  EXPECT_EQ(r.Summary(true).gait, GaitClass::kFall);
}

TEST(GaitClass, SupportHandedOverWithoutOverlapIsAWalk) {
  // Each foot on the incline exactly half of every stride, the other landing as it lifts: no
  // double support, no flight, as a rigid-legged walker's instantaneous heel strike. Walking is
  // "always a foot on the ground" (docs/gaits.md): every stride walks.
  Pattern p = Walking();
  p.duty = {0.5, 0.5};
  const GaitSummary g = Summarise(p);
  EXPECT_LT(g.double_support_fraction, 0.01);
  EXPECT_LT(g.flight_fraction, 0.01);
  EXPECT_EQ(g.gait, GaitClass::kWalk);
  EXPECT_EQ(g.class_steps, g.strides);
}

// The compass gait's heel strike in pdw's soft contact (measured on configs/validation/compass_gait):
// the support passes from foot to foot at an instant, and the new stance foot rebounds a few
// micrometres off the incline for 20 ms (1.4% of the stride), with the old one already swinging.
// Per stride, two such rebounds: 2.7% of it with no foot touching.
Pattern CompassStrike(double rebound_height) {
  Pattern p = Walking();
  p.period = 1.47;
  p.duty = {0.5, 0.5};
  p.swing_height = rebound_height;
  return p;
}

GaitSummary SummariseWithRebounds(const Pattern& p) {
  GaitRecorder r({1.0, 0.0});
  const long long n = std::llround(p.duration / kDt);
  for (long long i = 0; i <= n; ++i) {
    StepSnapshot s = SnapshotAt(p, i * kDt);
    // 20 ms after each touchdown the new stance foot is off the incline: the rebound.
    for (int f = 0; f < 2; ++f) {
      double phase = std::fmod(i * kDt / p.period - p.onset[f], 1.0);
      if (phase < 0) phase += 1.0;
      if (phase * p.period < 0.02) {
        s.feet[f].in_contact = false;
        s.feet[f].height = p.swing_height;
      }
    }
    r.Add(s);
  }
  return r.Summary(false);
}

TEST(GaitClass, AHeelStrikeReboundIsNoFlightPhase) {
  // The old classifier read the rebounds as a flight phase in every stride and, as the duty factors
  // are not below 0.5, called the gait the nearer of walk and run: `run`.
  const GaitSummary g = SummariseWithRebounds(CompassStrike(8e-6));
  EXPECT_GT(g.flight_strides, 0.9);  // the descriptor still sees time with no foot touching
  EXPECT_EQ(g.gait, GaitClass::kWalk);
  EXPECT_EQ(g.class_steps, g.strides);
  // The same pattern with the feet 5 cm off the incline is a real flight in every stride: a run.
  const GaitSummary run = SummariseWithRebounds(CompassStrike(0.05));
  EXPECT_EQ(run.gait, GaitClass::kRun);
}

TEST(GaitClass, AGaitWithNoFlightPhaseIsNeverRun) {
  // Whatever the duty factors and double support: no interval with no foot touching, no `run`.
  for (double duty : {0.3, 0.4, 0.45, 0.5, 0.55, 0.7}) {
    Pattern p = Walking();
    p.duty = {duty, 1.0 - duty + 1e-3};  // the second foot covers every moment the first is up
    p.onset = {0.0, duty - 1e-3};
    const GaitSummary g = Summarise(p);
    ASSERT_EQ(g.flight_fraction, 0.0) << duty;
    EXPECT_NE(g.gait, GaitClass::kRun) << duty;
  }
}

TEST(GaitClass, ARunWithAFootDownHalfTheTimeIsNoCleanRun) {
  // Flight and no double support in every stride, but the left foot is down 60% of the time.
  Pattern p = Walking();
  p.duty = {0.6, 0.25};
  p.onset = {0.0, 0.65};
  const GaitSummary g = Summarise(p);
  EXPECT_NEAR(g.flight_strides, 1.0, 1e-12);
  EXPECT_EQ(g.gait, GaitClass::kRun);  // its strides are running strides
  EXPECT_EQ(g.class_steps, 0);         // but duty factors below 0.5 are part of a run
}

TEST(GaitClass, AWalkWithAFootDownLessThanHalfTheTimeIsNoCleanWalk) {
  // Double support and no flight in every stride, but the right foot is down only 45% of the time.
  Pattern p = Walking();
  p.duty = {0.6, 0.45};
  p.onset = {0.95, 0.5};
  const GaitSummary g = Summarise(p);
  EXPECT_GT(g.double_support_fraction, 0.04);
  EXPECT_LT(g.flight_fraction, 0.01);
  EXPECT_EQ(g.gait, GaitClass::kWalk);
  EXPECT_EQ(g.class_steps, 0);
  p.duty = {0.6, 0.5};  // both at least 0.5: a clean walk
  p.onset = {0.95, 0.5};
  const GaitSummary clean = Summarise(p);
  EXPECT_EQ(clean.gait, GaitClass::kWalk);
  EXPECT_EQ(clean.class_steps, clean.strides);
}

TEST(GaitClass, TheReferenceFootIsTheOneWithMoreStridesNotTheFirstDown) {
  // The left foot touches once at the start; from then on the right foot hops alone.
  Pattern p = Running();
  p.steps = {false, true};
  GaitRecorder r({1.0, 0.1});
  for (long long i = 0; i <= 10000; ++i) {
    StepSnapshot s = SnapshotAt(p, i * kDt);
    if (i >= 50 && i < 150) s.feet[0].in_contact = s.feet[0].down = true;
    r.Add(s);
  }
  const GaitSummary g = r.Summary(false);
  EXPECT_EQ(g.gait, GaitClass::kHop);
  EXPECT_GT(g.strides, 5);
}

TEST(GaitClass, ContactChatterIsNeitherFlightNorDoubleSupport) {
  // A walk whose stance foot bounces off the incline for 3 ms once a stride (0.3% of it): the soft
  // contact model's chatter, not a flight phase.
  Pattern p = Walking();
  GaitRecorder r({1.0, 0.1});
  for (long long i = 0; i <= 10000; ++i) {
    StepSnapshot s = SnapshotAt(p, i * kDt);
    if (i % 1000 >= 300 && i % 1000 < 303) s.feet[0].in_contact = false;  // left alone in stance then
    r.Add(s);
  }
  const GaitSummary g = r.Summary(false);
  EXPECT_GT(g.flight_fraction, 0.002);  // the bounces are there
  EXPECT_EQ(g.flight_strides, 0.0);     // but no stride has a flight phase
  EXPECT_EQ(g.gait, GaitClass::kWalk);
  EXPECT_EQ(g.class_steps, g.strides);
}

// --- Names, table and JSON -------------------------------------------------------------------

TEST(GaitClass, NamesRoundTrip) {
  for (int i = 0; i <= static_cast<int>(GaitClass::kWalk); ++i) {
    const auto c = static_cast<GaitClass>(i);
    EXPECT_EQ(ParseGaitClass(ToString(c)), c);
  }
  EXPECT_EQ(ParseGaitClass("skip"), GaitClass::kSkip);
  EXPECT_EQ(ParseGaitClass("gallop"), std::nullopt);
}

TEST(GaitDescriptors, TableNamesAreUniqueAndGettersReadTheirField) {
  std::set<std::string> names;
  for (const GaitDescriptor& d : GaitDescriptors()) {
    EXPECT_TRUE(names.insert(std::string(d.name)).second) << d.name;
    EXPECT_FALSE(d.unit.empty());
    EXPECT_FALSE(d.description.empty());
  }
  Pattern p = Walking();
  p.duty = {0.6, 0.55};
  p.slip = 0.2;
  const GaitSummary g = Summarise(p);
  EXPECT_EQ(FindGaitDescriptor("duty_factor_left")->get(g), g.duty_factor[0]);
  EXPECT_EQ(FindGaitDescriptor("duty_factor_right")->get(g), g.duty_factor[1]);
  EXPECT_EQ(FindGaitDescriptor("foot_slip")->get(g), g.foot_slip);
  EXPECT_EQ(FindGaitDescriptor("step_length")->get(g), g.step_length);
  EXPECT_EQ(std::string(FindGaitDescriptor("step_frequency")->unit), "Hz");
  EXPECT_EQ(FindGaitDescriptor("class"), nullptr);
}

TEST(GaitDescriptors, JsonRoundTripsEveryDescriptor) {
  Pattern p = Walking();
  p.duty = {0.6, 0.55};
  p.slip = 0.2;
  const GaitSummary g = Summarise(p);
  const nlohmann::json j = ToJson(g);
  EXPECT_EQ(j.at("class"), "walk");
  EXPECT_EQ(j.size(), GaitDescriptors().size() + 3);  // class, class_steps, strides
  const GaitSummary back = GaitSummaryFromJson(j);
  EXPECT_EQ(back.gait, g.gait);
  EXPECT_EQ(back.class_steps, g.class_steps);
  EXPECT_EQ(back.strides, g.strides);
  for (const GaitDescriptor& d : GaitDescriptors()) EXPECT_EQ(d.get(back), d.get(g)) << d.name;
  nlohmann::json bad = j;
  bad["class"] = "gallop";
  EXPECT_THROW(GaitSummaryFromJson(bad), nlohmann::json::exception);
}

// --- The reference bodies --------------------------------------------------------------------

/// Feeds its own recorder from Simulation::snapshot(), as an observer (the lead's seam).
class GaitObserver : public SimulationObserver {
 public:
  void OnStart(const Simulation& sim) override {
    recorder_.emplace(GaitBodyOf(sim.spec()));
    recorder_->Add(sim.snapshot());
  }
  void OnStep(const Simulation& sim) override { Add(sim.snapshot()); }
  // NOTE: the step on which the body dies makes Step() return false, so OnStep never sees it;
  // OnEnd adds that last snapshot (it is the state the death rule judged).
  void OnEnd(const Simulation& sim, const Evaluation& e) override {
    Add(sim.snapshot());
    summary_ = recorder_->Summary(IsFall(e.death));
  }
  const GaitSummary& summary() const { return summary_; }

 private:
  void Add(const StepSnapshot& s) {
    if (s.time > last_) recorder_->Add(s);
    last_ = s.time;
  }
  double last_ = 0;
  std::optional<GaitRecorder> recorder_;
  GaitSummary summary_;
};

TEST(GaitOfBodies, ReferenceWalkerWalks) {
  const Config c = ReferenceConfig();
  GaitObserver watch;
  const Evaluation e = Evaluate(ReferenceGenome(c), c, &watch);
  EXPECT_EQ(e.gait.gait, GaitClass::kWalk) << ToJson(e.gait).dump();
  EXPECT_EQ(e.gait.class_steps, e.steps);  // every Fig. 6 double step is a walking stride
  EXPECT_GT(e.gait.double_support_fraction, 0.05);
  EXPECT_EQ(e.gait.flight_strides, 0.0);
  // What the observer seam sees is what the evaluation reports (the last snapshot included).
  EXPECT_EQ(ToJson(watch.summary()), ToJson(e.gait));
}

TEST(GaitOfBodies, RunnerIsNeitherWalkNorRun) {
  const Config c = RunnerConfig();
  const Evaluation e = Evaluate(LoadGenome(SourcePath("configs/genomes/runner.json"), c), c);
  EXPECT_NE(e.gait.gait, GaitClass::kWalk) << ToJson(e.gait).dump();
  EXPECT_NE(e.gait.gait, GaitClass::kRun);
  EXPECT_GT(e.gait.flight_fraction, 0.5);  // the "airborne 62%"
  EXPECT_GT(e.steps, 10);                  // Fig. 6 still counts it stepping
  EXPECT_EQ(e.gait.class_steps, 0);        // but no steps of its class are credited to a wheel
}

TEST(GaitOfBodies, TheSkipperSkips) {
  // Session 14's certified period-2 gait (docs/search.md), classed run before the class skip: its
  // feet land L R R L L ..., each landing after a flight.
  const Config c = LoadConfig(SourcePath("configs/experiments/runner_map_elites_planar_free_swing.yaml"));
  const Evaluation e = Evaluate(LoadGenome(SourcePath("configs/genomes/skipper_planar.json"), c), c);
  EXPECT_EQ(e.gait.gait, GaitClass::kSkip) << ToJson(e.gait).dump();
  EXPECT_EQ(e.gait.class_steps, e.gait.strides);
  EXPECT_EQ(e.gait.double_support_fraction, 0.0);
  EXPECT_GT(e.gait.flight_strides, 0.9);
}

TEST(GaitOfBodies, BallLikeFlyerIsNeitherWalkNorRun) {
  const Config c = LoadConfig(SourcePath("configs/flyer.yaml"));
  const Evaluation e = Evaluate(LoadGenome(SourcePath("configs/genomes/flyer.json"), c), c);
  EXPECT_GT(e.froude, 20.0);
  EXPECT_GT(e.gait.flight_fraction, 0.8);
  EXPECT_NE(e.gait.gait, GaitClass::kWalk) << ToJson(e.gait).dump();
  EXPECT_NE(e.gait.gait, GaitClass::kRun);
  EXPECT_EQ(e.gait.class_steps, 0);
}

TEST(GaitOfBodies, EvaluationJsonKeepsItsKeysAndAddsGait) {
  const Config c = ReferenceConfig();
  const Evaluation e = Evaluate(ReferenceGenome(c), c);
  const nlohmann::json j = ToJson(e);
  ASSERT_TRUE(j.contains("gait"));
  EXPECT_EQ(j.at("gait").at("class"), "walk");
  const Evaluation back = EvaluationFromJson(j);
  EXPECT_EQ(ToJson(back), j);
  // A checkpoint written before gait analysis still reads.
  nlohmann::json old = j;
  old.erase("gait");
  EXPECT_EQ(EvaluationFromJson(old).gait.gait, GaitClass::kFall);
}

}  // namespace
}  // namespace pdw
