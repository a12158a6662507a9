// The simulated walker's stride map and the analysis of real bodies: the map follows the life it was
// made from, is deterministic and smooth where the analysis needs it, and its fixed point and
// multipliers describe what the simulated body actually does.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <thread>

#include <nlohmann/json.hpp>

#include "analysis/fixed_point.hpp"
#include "analysis/floquet.hpp"
#include "analysis/robustness.hpp"
#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"
#include "walker_analysis/walker_analysis.hpp"
#include "walker_analysis/walker_stride_map.hpp"

namespace pdw {
namespace {

using testing_support::ReferenceConfig;
using testing_support::ReferenceSpec;

const WalkerStrideMap& ReferenceMap() {
  static const WalkerStrideMap map = *WalkerStrideMap::FromLife(ReferenceSpec(), ReferenceConfig().simulation, -2);
  return map;
}

NewtonOptions WalkerNewton() {
  NewtonOptions o;
  o.tolerance = 1e-9;
  o.relative_step = 1e-6;
  o.max_iterations = 20;
  return o;
}

const FixedPoint& ReferenceOrbit() {
  static const FixedPoint fp = FindFixedPoint(ReferenceMap().AsStrideMap(), ReferenceMap().base_state(), WalkerNewton());
  return fp;
}

TEST(WalkerStrideMap, FollowsTheLifeItWasMadeFrom) {
  const WalkerStrideMap& map = ReferenceMap();
  ASSERT_GE(map.crossings().size(), 30u);  // the reference walker walks its whole life
  // From each late touchdown of the life, one stride of the map lands where the life's next
  // touchdown is. They differ by the life's fixed steps (the map's contacts start on their step),
  // measured 1.2e-3; a wrong lift (a joint's frame, a sign) is off by 0.1 or falls.
  for (std::size_t k = map.crossings().size() - 6; k + 1 < map.crossings().size(); ++k) {
    const auto next = map(map.crossings()[k].state);
    ASSERT_TRUE(next) << k;
    EXPECT_LT((*next - map.crossings()[k + 1].state).cwiseAbs().maxCoeff(), 1e-2) << k;
  }
}

TEST(WalkerStrideMap, IsDeterministicOnEveryThread) {
  const WalkerStrideMap& map = ReferenceMap();
  Eigen::VectorXd x = map.base_state();
  x(3) += 1e-3;
  const auto a = map(x);
  std::optional<Eigen::VectorXd> b;
  std::thread t([&] { b = map(x); });
  t.join();
  ASSERT_TRUE(a && b);
  EXPECT_EQ(*a, *b);  // bitwise
}

TEST(WalkerStrideMap, IsSmoothAtTheScaleOfItsDifferenceStep) {
  // Touchdown-aligned steps make the map smooth near the gait: along a line, second differences at
  // a spacing of 1e-6 stay at the level of rounding and curvature. With contacts that start on the
  // fixed step grid the same probe measured jumps of 1e-3 (docs/analysis.md).
  const WalkerStrideMap& map = ReferenceMap();
  const Eigen::VectorXd x0 = map.base_state();
  Eigen::VectorXd d(x0.size());
  for (Eigen::Index i = 0; i < d.size(); ++i) d(i) = std::sin(3.0 * static_cast<double>(i) + 1.0);
  d.normalize();
  std::vector<Eigen::VectorXd> f;
  for (int k = 0; k < 21; ++k) f.push_back(*map(x0 + 1e-6 * k * d));
  double worst = 0;
  for (std::size_t k = 1; k + 1 < f.size(); ++k) worst = std::max(worst, (f[k + 1] - 2 * f[k] + f[k - 1]).cwiseAbs().maxCoeff());
  EXPECT_LT(worst, 1e-7);
}

TEST(WalkerStrideMap, TheReferenceWalkerHasAStablePeriodOneOrbit) {
  const FixedPoint& fp = ReferenceOrbit();
  ASSERT_TRUE(fp.converged) << fp.failure << " residual " << fp.residual;
  EXPECT_EQ(fp.period, 1);
  EXPECT_LE(fp.residual, 1e-9);
  const Floquet f = FloquetMultipliers(fp.jacobian);
  EXPECT_TRUE(f.stable);
  // The orbit is the gait the body walks: the life's last touchdowns are near it.
  EXPECT_LT((ReferenceMap().crossings().back().state - fp.state).cwiseAbs().maxCoeff(), 1e-2);
}

TEST(WalkerStrideMap, TheLargestMultiplierIsHowFastTheBodyReturns) {
  // Physics, not algebra: push the body off its orbit along the dominant eigenvector and let it
  // walk. The deviation must shrink by |lambda_max| a stride, as the Floquet multiplier says.
  const FixedPoint& fp = ReferenceOrbit();
  ASSERT_TRUE(fp.converged);
  Eigen::EigenSolver<Eigen::MatrixXd> es(fp.jacobian);
  Eigen::Index top = 0;
  es.eigenvalues().cwiseAbs().maxCoeff(&top);
  ASSERT_LT(std::abs(es.eigenvalues()(top).imag()), 1e-9) << "the reference's dominant multiplier is real";
  const double lambda = es.eigenvalues()(top).real();
  const Eigen::VectorXd v = es.eigenvectors().col(top).real().normalized();
  const auto& map = ReferenceMap();
  Eigen::VectorXd x = fp.state + 1e-4 * v;
  double before = 1e-4;
  for (int s = 0; s < 4; ++s) {
    const auto next = map(x);
    ASSERT_TRUE(next);
    x = *next;
    const double after = (x - fp.state).norm();
    EXPECT_NEAR(after / before, std::abs(lambda), 0.05) << "stride " << s;
    before = after;
  }
}

TEST(WalkerAnalysis, TheRunnerIsNotCertified) {
  WalkerAnalysisOptions o;
  o.robustness = false;
  o.periods = {1, 2};
  o.fallback_steps = {};
  const Config c = testing_support::RunnerConfig();
  const WalkerAnalysis a = AnalyzeWalker(LoadGenome(testing_support::SourcePath("configs/genomes/runner.json"), c), c, o);
  EXPECT_NE(a.evaluation.gait.gait, GaitClass::kRun);
  EXPECT_NE(a.evaluation.gait.gait, GaitClass::kWalk);
  EXPECT_FALSE(IsCertified(a));
  EXPECT_NE(a.verdict.find("no periodic orbit"), std::string::npos) << a.verdict;
}

// The slope sweep continues the analysis's own orbit at its period. A planar body of the runner
// search on a stable period-2 orbit (data/planar_period2.*): started, as the sweep once was, at
// period 1 from the life's touchdown, Newton found no orbit at the body's own slope (measured), so
// the sweep reported no gait where the analysis had just certified one.
TEST(WalkerAnalysis, TheSlopeSweepContinuesAPeriodTwoOrbitAtItsPeriod) {
  const Config c = LoadConfig(testing_support::SourcePath("tests/walker_analysis/data/planar_period2.yaml"));
  const Genome g = LoadGenome(testing_support::SourcePath("tests/walker_analysis/data/planar_period2.json"), c);
  WalkerAnalysisOptions o;
  o.robustness = false;
  const WalkerAnalysis a = AnalyzeWalker(g, c, o);
  ASSERT_TRUE(a.fixed_point.converged);
  ASSERT_EQ(a.fixed_point.period, 2);
  ASSERT_TRUE(IsCertified(a));
  const double own = ToSi(Gene::slope, g[Gene::slope]);  // rad, as the sweep takes it
  const Continuation sweep = SweepSlope(g, c, o, a, {own}, 8, 8);
  ASSERT_EQ(sweep.points.size(), 1u);
  const ContinuationPoint& p = sweep.points[0];
  ASSERT_TRUE(p.fixed_point.converged) << p.fixed_point.failure;
  EXPECT_EQ(p.fixed_point.period, 2);
  // The same orbit on the same map: Newton starts on it and stays (within its tolerance).
  EXPECT_LT((p.fixed_point.state - a.fixed_point.state).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NEAR(p.floquet.max_abs, a.floquet.max_abs, 1e-6);
  EXPECT_EQ(p.attractor_period, 2);  // and the attractor from it repeats every second stride
}

// A sweep over a gene continues the orbit on the body with that gene's value: the reference walker's
// orbit followed from its own hip mass (5.49 kg) to 5.6 kg is the orbit the analysis finds of the
// body built with 5.6 kg from its own life. Would fail were the value not applied (the orbit stays
// the 5.49 kg one, 0.004 away in the leg's spin), applied to another gene or in another unit,
// or the gene lost between the sweep and its trials (5.6 would be taken as a slope in rad).
TEST(WalkerAnalysis, AGeneSweepFindsTheOrbitOfTheBodyBuiltWithThatValue) {
  const Config c = ReferenceConfig();
  const Genome g = testing_support::ReferenceGenome(c);
  WalkerAnalysisOptions o;
  o.robustness = false;
  const WalkerAnalysis own = AnalyzeWalker(g, c, o);
  ASSERT_TRUE(IsCertified(own));
  ASSERT_LT(g[Gene::m_h], 5.6);
  const Continuation sweep = SweepGene(g, c, o, own, Gene::m_h, {5.6}, 8, 8);
  ASSERT_EQ(sweep.points.size(), 1u);
  const ContinuationPoint& p = sweep.points[0];
  EXPECT_EQ(p.parameter, 5.6);  // in the gene's own unit, kg
  ASSERT_TRUE(p.fixed_point.converged) << p.fixed_point.failure;

  Genome heavier = g;
  heavier[Gene::m_h] = 5.6;
  const WalkerAnalysis built = AnalyzeWalker(heavier, c, o);
  ASSERT_TRUE(built.fixed_point.converged) << built.verdict;
  // NOTE: the first three coordinates, the left upper leg's orientation, are measured from each
  // map's own first touchdown (WalkerSection's reference), which the two lives reach in other
  // poses; the others (the split, the springs, the velocities and rates) are the body's alone.
  const int n = static_cast<int>(p.fixed_point.state.size()) - 3;
  ASSERT_EQ(own.coordinates[3], "inter_leg_angle");
  const double apart = (p.fixed_point.state - own.fixed_point.state).tail(n).cwiseAbs().maxCoeff();
  EXPECT_GT(apart, 1e-3) << "the hip mass moves the orbit";
  EXPECT_LT((p.fixed_point.state - built.fixed_point.state).tail(n).cwiseAbs().maxCoeff(), 1e-4 * apart);
  EXPECT_NEAR(p.floquet.max_abs, built.floquet.max_abs, 1e-4);
}

// The orbit's own strides, judged as a life's are: the reference walker's orbit walks, the skip's
// period-2 orbit has one stride in which the other foot lands twice and one in which it does not
// land, and the orbit found near the first touchdown of a body that falls after three running
// strides runs. Would fail were the strides read from the life (938's life ends in a fall, the
// skip's would give 37 strides), from the base touchdown rather than the fixed point, or were the
// recorder's strides before the section counted.
TEST(WalkerAnalysis, AnOrbitsOwnStridesSayWhetherItWalksSkipsOrRuns) {
  WalkerAnalysisOptions o;
  o.robustness = false;
  const Config ref = ReferenceConfig();
  const WalkerAnalysis walker = AnalyzeWalker(testing_support::ReferenceGenome(ref), ref, o);
  ASSERT_TRUE(walker.fixed_point.converged);
  EXPECT_EQ(walker.orbit_strides, std::vector<StrideKind>{StrideKind::kWalking});

  const auto data = [](const std::string& stem) {
    const Config c = LoadConfig(testing_support::SourcePath("tests/walker_analysis/data/" + stem + ".yaml"));
    return std::pair(c, LoadGenome(testing_support::SourcePath("tests/walker_analysis/data/" + stem + ".json"), c));
  };
  const auto [skip_config, skip_genome] = data("planar_period2");
  const WalkerAnalysis skip = AnalyzeWalker(skip_genome, skip_config, o);
  ASSERT_TRUE(skip.fixed_point.converged);
  ASSERT_EQ(skip.fixed_point.period, 2);
  EXPECT_EQ(skip.evaluation.gait.gait, GaitClass::kSkip);
  ASSERT_EQ(skip.orbit_strides.size(), 2u);
  EXPECT_NE(std::find(skip.orbit_strides.begin(), skip.orbit_strides.end(), StrideKind::kTwice), skip.orbit_strides.end());
  EXPECT_NE(std::find(skip.orbit_strides.begin(), skip.orbit_strides.end(), StrideKind::kOneFoot), skip.orbit_strides.end());

  const auto [run_config, run_genome] = data("planar_runner_transient");
  WalkerAnalysisOptions first = o;
  first.base = 0;
  const WalkerAnalysis runner = AnalyzeWalker(run_genome, run_config, first);
  ASSERT_TRUE(runner.fixed_point.converged) << runner.verdict;
  EXPECT_EQ(runner.fixed_point.period, 1);
  EXPECT_EQ(runner.orbit_strides, std::vector<StrideKind>{StrideKind::kRunning});
  EXPECT_EQ(StrideKindName(StrideKind::kRunning), "running");
}

// A gene that shapes the body is not swept: the section's coordinates are built on the shape.
TEST(WalkerAnalysis, AGeneSweepRefusesALengthAndAMapRefusesAnotherShape) {
  EXPECT_TRUE(IsSweepableGene(Gene::kappa_hip));
  EXPECT_TRUE(IsSweepableGene(Gene::m_foot));
  EXPECT_FALSE(IsSweepableGene(Gene::l_l1));
  EXPECT_FALSE(IsSweepableGene(Gene::r_foot));
  EXPECT_FALSE(IsSweepableGene(Gene::theta_ini));
  EXPECT_FALSE(IsSweepableGene(Gene::slope)) << "the slope has its own sweep, in rad";
  const Config c = ReferenceConfig();
  const Genome g = testing_support::ReferenceGenome(c);
  EXPECT_THROW(SweepGene(g, c, {}, WalkerAnalysis{}, Gene::l_l1, {0.4}, 8, 8), std::invalid_argument);
  WalkerSpec longer = ReferenceMap().spec();
  longer.upper.length *= 1.01;
  EXPECT_THROW(ReferenceMap().WithBody(longer), std::invalid_argument);
  WalkerSpec springier = ReferenceMap().spec();
  springier.hip_stiffness *= 1.01;
  springier.torso_mass *= 1.01;
  EXPECT_NO_THROW(ReferenceMap().WithBody(springier));
}

// "Certified at both steps" is one orbit's: at the same period at half the time step, with the
// life there keeping to it. Made-up analyses: would fail were the period not compared, either
// certificate not asked, or the half step's life not asked to repeat at a divisor of the period.
TEST(WalkerAnalysis, CertifiedAtBothStepsIsOneOrbitAtOnePeriod) {
  auto orbit = [](bool converged, int period, bool stable, int life_period = 1, bool life_periodic = true) {
    WalkerAnalysis a;
    a.fixed_point.converged = converged;
    a.fixed_point.period = period;
    a.floquet.stable = stable;
    a.evaluation.limit_cycle.period = life_period;
    a.evaluation.limit_cycle.periodic = life_periodic;
    return a;
  };
  EXPECT_TRUE(CertifiedAtBothSteps(orbit(true, 1, true), orbit(true, 1, true)));
  EXPECT_TRUE(CertifiedAtBothSteps(orbit(true, 2, true), orbit(true, 2, true)));
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 1, true), orbit(true, 1, true, 2))) << "a period-2 life is off a period-1 orbit";
  EXPECT_TRUE(CertifiedAtBothSteps(orbit(true, 2, true), orbit(true, 2, true, 1))) << "a period-1 life keeps to a period-2 orbit";
  EXPECT_TRUE(CertifiedAtBothSteps(orbit(true, 4, true), orbit(true, 4, true, 4))) << "pdw analyze's period 4";
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 2, true), orbit(true, 1, true))) << "another orbit";
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 1, true), orbit(true, 1, false)));
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 1, true), orbit(false, 1, true)));
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 1, false), orbit(true, 1, true)));
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 1, true), orbit(true, 1, true, 1, false))) << "the life off its cycle";
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 1, true), orbit(true, 1, true, 4))) << "a life of period 4";
  EXPECT_FALSE(CertifiedAtBothSteps(orbit(true, 1, true), orbit(true, 1, true, 0, false))) << "too few touchdowns";
  // The config step's life is not asked: a certify_top candidate need not have repeated there.
  EXPECT_TRUE(CertifiedAtBothSteps(orbit(true, 1, true, 1, false), orbit(true, 1, true)));
}

// At half the step the analysis continues the orbit found at the config's step: Newton starts from
// its fixed point, at its period. From there it converges on the reference walker only with the
// 1e-3 difference step, whose Jacobian reads max |multiplier| 0.674; started again on the orbit
// found, the 1e-6 step gives 0.7474, the multiplier found from the half-step life itself
// (docs/analysis.md). Would fail without that second start, or with a guess of the wrong size
// taken without a word.
TEST(WalkerAnalysis, AtHalfTheStepTheOrbitIsContinuedFromTheConfigsStep) {
  WalkerAnalysisOptions o;
  o.robustness = false;
  const Config c = ReferenceConfig();
  const Genome g = testing_support::ReferenceGenome(c);
  const WalkerAnalysis a = AnalyzeWalker(g, c, o);
  ASSERT_TRUE(IsCertified(a));
  ASSERT_EQ(a.fixed_point.period, 1);
  const WalkerAnalysis half = AnalyzeAtHalfTheStep(g, c, a, o);
  EXPECT_TRUE(CertifiedAtBothSteps(a, half));
  EXPECT_NEAR(half.floquet.max_abs, 0.7474, 5e-4);
  EXPECT_EQ(half.relative_step, o.relative_step);
  EXPECT_EQ(half.settled_strides, 0);
  WalkerAnalysisOptions wrong = o;
  wrong.guess = Eigen::VectorXd::Zero(3);
  EXPECT_THROW(AnalyzeWalker(g, c, wrong), std::invalid_argument);
  // Only the orbit's own period is searched there: the period-1 orbit asked for as a period-2 one
  // is found on the 2-fold map (twice the strides per Jacobian), reported at its least period, 1,
  // and is not the same orbit. Would fail were the half-step analysis to search its own list of
  // periods whatever the orbit's.
  WalkerAnalysis as_period_two = a;
  as_period_two.fixed_point.period = 2;
  const WalkerAnalysis twofold = AnalyzeAtHalfTheStep(g, c, as_period_two, o);
  ASSERT_TRUE(twofold.fixed_point.converged);
  EXPECT_EQ(twofold.fixed_point.period, 1);
  EXPECT_GT(twofold.fixed_point.map_evaluations, half.fixed_point.map_evaluations);
  EXPECT_FALSE(CertifiedAtBothSteps(as_period_two, twofold));
}

TEST(WalkerAnalysis, RobustnessIsTheSameForAnyNumberOfThreads) {
  WalkerAnalysisOptions o;
  o.basin_samples = o.build_samples = o.slope_samples = 4;
  o.push_resolution = 0.05;
  o.max_returns = 20;
  o.slope_strides = 4;
  o.build_steps = 4;
  const Config c = ReferenceConfig();
  const Genome g = testing_support::ReferenceGenome(c);
  o.threads = 1;
  const WalkerAnalysis one = AnalyzeWalker(g, c, o);
  o.threads = 2;
  const WalkerAnalysis two = AnalyzeWalker(g, c, o);
  ASSERT_TRUE(one.robustness && two.robustness);
  EXPECT_EQ(ToJson(one).dump(), ToJson(two).dump());
  EXPECT_TRUE(IsCertified(one));
  // A push the body survives is smaller than one it does not, and both are found.
  EXPECT_GT(one.robustness->push_forward.largest, 0);
  EXPECT_LE(one.robustness->push_forward.largest, one.robustness->push_forward.smallest_failing);
}

TEST(WalkerAnalysis, AShortLifeFindsTheStableOrbitOfALongOne) {
  WalkerAnalysisOptions o;
  o.robustness = false;
  const Config long_life = ReferenceConfig();
  const Genome g = testing_support::ReferenceGenome(long_life);
  Config short_life = long_life;
  short_life.simulation.max_time = 5;
  // From its 5-s life's base touchdown, in the transient, Newton finds an unstable orbit (measured
  // max |multiplier| 1.2746); the analysis walks on 30 strides and finds the 30-s life's own.
  o.settle_strides = 0;
  const WalkerAnalysis first = AnalyzeWalker(g, short_life, o);
  ASSERT_TRUE(first.fixed_point.converged);
  EXPECT_GT(first.floquet.max_abs, 1.0);
  o.settle_strides = 30;
  const WalkerAnalysis settled = AnalyzeWalker(g, short_life, o);
  const WalkerAnalysis reference = AnalyzeWalker(g, long_life, o);
  ASSERT_TRUE(settled.fixed_point.converged && reference.fixed_point.converged);
  EXPECT_EQ(reference.settled_strides, 0);  // stable from its own base: no second try
  EXPECT_EQ(settled.settled_strides, 30);
  EXPECT_TRUE(IsCertified(settled));
  // The same orbit: found to 1e-9 from either guess (measured: the multipliers within 1e-8).
  EXPECT_NEAR(settled.floquet.max_abs, reference.floquet.max_abs, 1e-6);
  EXPECT_LT((settled.fixed_point.state - reference.fixed_point.state).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_EQ(ToJson(settled)["fixed_point"]["settled_strides"].get<int>(), 30);
}

TEST(PushPhase, AZeroPushLeavesTheStrideAtAnyPhase) {
  const WalkerStrideMap& map = ReferenceMap();
  const Eigen::VectorXd x = map.base_state();
  const auto plain = map(x);
  const auto time = map.StrideTime(x);
  ASSERT_TRUE(plain && time);
  EXPECT_GT(*time, 0.3);  // the reference walker's stride is 0.8 s
  for (double phase : {0.0, 0.3, 0.7}) {
    const auto zero = map.StrideWithPush(x, phase * *time, Eigen::Vector3d::Zero());
    ASSERT_TRUE(zero) << phase;
    // Nothing added: the same stride to rounding. NOTE: not bit for bit: the push sets the state
    // back through SaveState, which renormalises the quaternions (Simulation::SaveState).
    EXPECT_LT((*zero - *plain).cwiseAbs().maxCoeff(), 1e-9) << phase;
    // A push acts (a push that was never applied, or applied to no body, would leave the stride).
    const auto pushed = map.StrideWithPush(x, phase * *time, Eigen::Vector3d(0.05, 0, 0));
    ASSERT_TRUE(pushed) << phase;
    EXPECT_GT((*pushed - *plain).cwiseAbs().maxCoeff(), 1e-4) << phase;
  }
}

TEST(PushPhase, PhaseZeroIsThePushAtTheSectionAndLaterPhasesAreMeasured) {
  WalkerAnalysisOptions o;
  o.basin_samples = o.build_samples = o.slope_samples = 1;
  o.push_resolution = 0.05;
  o.max_returns = 20;
  o.slope_strides = 1;
  o.build_steps = 1;
  o.threads = 2;
  const Config c = ReferenceConfig();
  const Genome g = testing_support::ReferenceGenome(c);
  const WalkerAnalysis at0 = AnalyzeWalker(g, c, o);
  ASSERT_TRUE(at0.robustness);
  // Phase 0 is the push pdw measured before it had phases: a change of the root's velocity
  // coordinate at the section, bisected on the orbit; the same bits.
  ReturnCriterion back;
  back.max_returns = o.max_returns;
  back.tolerance = o.return_tolerance;
  const WalkerStrideMap& map = ReferenceMap();
  const BisectionResult before = LargestReturningPerturbation(
      map.AsStrideMap(), at0.fixed_point.orbit, map.section().PushDirection(WalkerSection::kLegVx),
      o.push_max, o.push_resolution, back);
  EXPECT_EQ(at0.robustness->push_forward.largest, before.largest);
  EXPECT_EQ(at0.robustness->push_forward.smallest_failing, before.smallest_failing);
  EXPECT_EQ(at0.robustness->push_forward.trials, before.trials);
  EXPECT_EQ(at0.robustness->push_phase, 0.0);
  EXPECT_EQ(at0.robustness->push_time, 0.0);
  // Half a stride later the push goes through the simulation: its time is half the orbit's stride,
  // and the bisection brackets a limit (a push that were not applied would saturate at push_max).
  o.push_phase = 0.5;
  const WalkerAnalysis at_half = AnalyzeWalker(g, c, o);
  ASSERT_TRUE(at_half.robustness);
  const auto stride = map.StrideTime(at0.fixed_point.orbit[0]);
  ASSERT_TRUE(stride);
  EXPECT_DOUBLE_EQ(at_half.robustness->push_time, 0.5 * *stride);
  EXPECT_FALSE(at_half.robustness->push_forward.saturated);
  EXPECT_LE(at_half.robustness->push_forward.largest, at_half.robustness->push_forward.smallest_failing);
  const nlohmann::json j = ToJson(at_half);
  EXPECT_EQ(j["robustness"]["push_phase"].get<double>(), 0.5);
  // Out of range is refused by the library too.
  o.push_phase = 1.0;
  EXPECT_THROW(AnalyzeWalker(g, c, o), std::invalid_argument);
}

// A stride whose touchdown cannot be cut above the incline ends with an ordinary step, not ODE's
// abort on a step of length 0 (Simulation::AlignedPhysicsStep). The points are orbit_stabilizer's
// (CMA-ES, --step 0.15, evaluations 28 and 269), printed to the last bit: a Newton search on body
// 938's section, for a body with its masses, springs and dampers changed, from the orbit of another.
TEST(WalkerStrideMap, AStrideWhoseTouchdownCannotBeCutAboveTheInclineEndsWithAFullStep) {
  const Config c = LoadConfig(testing_support::SourcePath("tests/walker_analysis/data/planar_runner_transient.yaml"));
  const Genome own = ApplyFixedGenes(
      LoadGenome(testing_support::SourcePath("tests/walker_analysis/data/planar_runner_transient.json"), c), c);
  const auto map = WalkerStrideMap::FromLife(SpecFor(own, c), c.simulation, 0);
  ASSERT_TRUE(map);
  NewtonOptions newton;
  newton.tolerance = WalkerAnalysisOptions{}.tolerance;
  const auto body = [&](std::array<double, 8> v) {
    Genome g = own;
    const Gene genes[] = {Gene::m_h, Gene::m_l1, Gene::m_l2, Gene::m_foot, Gene::k_leg, Gene::c_leg, Gene::kappa_hip, Gene::C_hip};
    for (std::size_t i = 0; i < 8; ++i) g[genes[i]] = v[i];
    return map->WithBody(MakeWalkerSpec(g, c));
  };
  const FixedPoint start = FindFixedPoint(map->AsStrideMap(), map->base_state(), newton);
  ASSERT_TRUE(start.converged);
  const FixedPoint near = FindFixedPoint(body({6.640430361774972, 1.0961548922971187, 1.3999396304750433,
                                               0.9996437372393765, 13189.604388772721, 99.55019114762392,
                                               0.34357559092636114, 0.00016089607152912006})
                                             .AsStrideMap(),
                                         start.state, newton);
  ASSERT_TRUE(near.converged) << near.failure;
  const FixedPoint far = FindFixedPoint(body({4.9996725859474607, 1.0161145963958129, 0.93971666081003613,
                                              0.9148049621219857, 4063.5549827343834, 199.94341626654969,
                                              0.017639934759575121, 0.032196207525431002})
                                            .AsStrideMap(),
                                        near.state, newton);
  // Before the fix the process ended in the search above; now the search ends, found or named.
  if (!far.converged) {
    EXPECT_FALSE(far.failure.empty());
  }
}

}  // namespace
}  // namespace pdw
