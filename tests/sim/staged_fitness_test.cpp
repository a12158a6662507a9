// The "staged" fitness (sim/evaluation.hpp): eq. 1 times 1 + the class steps times a reward for a
// stable cycle (its return error and its contraction). Term by term on constructed evaluations, and
// on the reference bodies through the one road (sim/evaluate.hpp).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/genes.hpp"
#include "core/genome.hpp"
#include "core/input_error.hpp"
#include "sim/evaluate.hpp"
#include "sim/evaluation.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using testing_support::SourcePath;

/// 12 strides of a walk on a period-2 cycle whose error is half the scale, contracting at 0.8.
Evaluation Constructed() { return testing_support::ConstructedWalk(0.8); }

FitnessDef Staged() {
  FitnessDef f;
  f.function = FitnessFunction::kStaged;
  return f;
}

double EquationOne(const Evaluation& e) { return Fitness(e, FitnessDef{}); }

TEST(StagedFitness, IsEquationOneTimesOnePlusClassStepsTimesTheCycleReward) {
  const Evaluation e = Constructed();
  const double stability = 1.0 / (1.0 + std::pow(0.8, 16));
  EXPECT_DOUBLE_EQ(StabilityReward(0.8), stability);
  // The period's own error (0.01, the period-2 one) against certified_scale 0.02: 1 / 1.5.
  EXPECT_DOUBLE_EQ(StagedReward(e.limit_cycle, 0.02), stability / 1.5);
  EXPECT_DOUBLE_EQ(Fitness(e, Staged()), EquationOne(e) * (1.0 + 12 * stability / 1.5));
}

TEST(StagedFitness, RewardsAStableCycleOverAnUnstableOne) {
  EXPECT_GT(StabilityReward(0.8), 0.95);
  EXPECT_EQ(StabilityReward(1.0), 0.5);
  EXPECT_LT(StabilityReward(1.2), 0.06);
  EXPECT_EQ(StabilityReward(0.0), 1.0);
  EXPECT_EQ(StabilityReward(-1.0), 0.5);  // not measured: no evidence either way
  Evaluation unstable = Constructed();
  unstable.limit_cycle.contraction = 1.3;
  EXPECT_GT(Fitness(Constructed(), Staged()), 3.0 * Fitness(unstable, Staged()));
}

TEST(StagedFitness, IsEquationOneWithoutACycleToJudge) {
  Evaluation fall = Constructed();
  fall.gait.gait = GaitClass::kFall;
  fall.gait.class_steps = 0;
  EXPECT_EQ(Fitness(fall, Staged()), EquationOne(fall));
  Evaluation unjudged = Constructed();
  unjudged.limit_cycle.period = 0;
  unjudged.limit_cycle.return_error = {-1.0, -1.0, -1.0};
  EXPECT_EQ(Fitness(unjudged, Staged()), EquationOne(unjudged));
  Evaluation exploded = Constructed();
  exploded.death = DeathReason::kExploded;
  EXPECT_EQ(Fitness(exploded, Staged()), 0.0);
}

TEST(StagedFitness, AFroudeFloorScalesTheStepsRewardByTheSpeedBelowIt) {
  EXPECT_EQ(FroudeShare(0.0001, 0.0), 1.0);  // off: every speed alike
  EXPECT_DOUBLE_EQ(FroudeShare(0.002, 0.01), 0.2);
  EXPECT_EQ(FroudeShare(0.05, 0.01), 1.0);  // at or above the floor: the whole reward
  EXPECT_EQ(FroudeShare(-1.0, 0.01), 0.0);  // never negative
  Evaluation slow = Constructed();
  slow.froude = 0.002;
  FitnessDef floored = Staged();
  floored.staged_froude_min = 0.01;
  const double reward = StagedReward(slow.limit_cycle, floored.certified_scale);
  // Only the steps' bonus is scaled: eq. 1 stays whole, so a slow walker still beats a fall.
  EXPECT_DOUBLE_EQ(Fitness(slow, floored), EquationOne(slow) * (1.0 + 12 * reward * 0.2));
  Evaluation fast = slow;
  fast.froude = 0.02;
  EXPECT_DOUBLE_EQ(Fitness(fast, floored), Fitness(fast, Staged()));
  // Without a cycle to judge there is no bonus to scale.
  Evaluation fall = slow;
  fall.gait.gait = GaitClass::kFall;
  fall.gait.class_steps = 0;
  EXPECT_EQ(Fitness(fall, floored), EquationOne(fall));
  // The key's default leaves the staged fitness bit for bit as it was.
  EXPECT_EQ(FitnessDef{}.staged_froude_min, 0.0);
  EXPECT_EQ(Fitness(slow, Staged()), EquationOne(slow) * (1.0 + 12 * reward));
}

TEST(StagedFitness, AFroudePowerSteepensTheShareBelowTheFloorOnly) {
  EXPECT_DOUBLE_EQ(FroudeShare(0.002, 0.01, 2.0), 0.04);
  EXPECT_DOUBLE_EQ(FroudeShare(0.001, 0.01, 3.0), 1e-3);
  EXPECT_EQ(FroudeShare(0.02, 0.01, 4.0), 1.0);     // at or above the floor the power changes nothing
  EXPECT_EQ(FroudeShare(0.0001, 0.0, 4.0), 1.0);    // no floor, no share to shape
  EXPECT_EQ(FroudeShare(-1.0, 0.01, 2.0), 0.0);
  // The default power is the proportional share, bit for bit (a wrong default or a pow() rounding
  // would move every staged_froude_min run of session 21).
  EXPECT_EQ(FitnessDef{}.staged_froude_power, 1.0);
  for (const double fr : {0.0003, 0.0017, 0.0049, 0.0071}) EXPECT_EQ(FroudeShare(fr, 0.01, 1.0), fr / 0.01);
  Evaluation slow = Constructed();
  slow.froude = 0.002;
  FitnessDef steep = Staged();
  steep.staged_froude_min = 0.01;
  steep.staged_froude_power = 2.0;
  const double reward = StagedReward(slow.limit_cycle, steep.certified_scale);
  EXPECT_DOUBLE_EQ(Fitness(slow, steep), EquationOne(slow) * (1.0 + 12 * reward * 0.04));
  // Steeper, a slow cycle is worth less than under the proportional share, and never below eq. 1.
  FitnessDef proportional = steep;
  proportional.staged_froude_power = 1.0;
  EXPECT_LT(Fitness(slow, steep), Fitness(slow, proportional));
  EXPECT_GT(Fitness(slow, steep), EquationOne(slow));
}

// fitness.staged_froude_max: above the ceiling eq. 1 counts the distance a body at the ceiling covers
// in the same life, sqrt(F g L) t. Catches a share of F / Fr (which would make speed cost, not
// stop paying), one applied below the ceiling, or one left out of the staged fitness.
TEST(StagedFitness, AFroudeCeilingPaysEquationOneForNoMoreThanTheCeilingsSpeed) {
  EXPECT_EQ(FroudeCeilingShare(0.5, 0.0), 1.0);    // off
  EXPECT_EQ(FroudeCeilingShare(0.004, 0.01), 1.0);  // below the ceiling
  EXPECT_EQ(FroudeCeilingShare(0.01, 0.01), 1.0);
  EXPECT_DOUBLE_EQ(FroudeCeilingShare(0.04, 0.01), 0.5);
  // A fast body (its Froude number from its own distance and life, as sim/metrics.cpp computes
  // it) scores what the same body would at the ceiling's distance in the same life.
  const double g = 9.81, leg = 0.4, ceiling = 0.001;
  Evaluation fast = Constructed();
  fast.froude = std::pow(fast.distance / fast.lifetime, 2) / (g * leg);
  ASSERT_GT(fast.froude, 4 * ceiling) << "the constructed walk must be fast for this test";
  FitnessDef capped = Staged();
  capped.staged_froude_max = ceiling;
  Evaluation at_ceiling = fast;
  at_ceiling.distance = std::sqrt(ceiling * g * leg) * fast.lifetime;
  EXPECT_NEAR(Fitness(fast, capped), Fitness(at_ceiling, Staged()), 1e-12 * Fitness(at_ceiling, Staged()));
  EXPECT_LT(Fitness(fast, capped), Fitness(fast, Staged()));
  // A body below the ceiling scores bit for bit what it scores without it.
  Evaluation slow = fast;
  slow.froude = ceiling / 2;
  EXPECT_EQ(Fitness(slow, capped), Fitness(slow, Staged()));
  // The staged fitness only: beside eq. 1 alone the key is refused, and it is left out of
  // config.yaml at its default.
  Config c = Config::Defaults();
  EXPECT_EQ(ToYaml(c).find("staged_froude_max"), std::string::npos);
  c.fitness.staged_froude_max = ceiling;
  EXPECT_THROW(Validate(c), InputError);
  c.fitness.function = FitnessFunction::kStaged;
  EXPECT_NO_THROW(Validate(c));
  EXPECT_EQ(ParseConfig(ToYaml(c), "resolved.yaml"), c);
}

TEST(TargetGait, CreditsTheClassStepsOnlyOfTheGaitItNames) {
  GaitSummary walk;
  walk.gait = GaitClass::kWalk;
  walk.class_steps = 12;
  GaitSummary run = walk;
  run.gait = GaitClass::kRun;
  EXPECT_EQ(TargetClassSteps(walk, TargetGait::kAny), 12);
  EXPECT_EQ(TargetClassSteps(run, TargetGait::kAny), 12);
  EXPECT_EQ(TargetClassSteps(walk, TargetGait::kWalk), 12);
  EXPECT_EQ(TargetClassSteps(walk, TargetGait::kRun), 0);
  EXPECT_EQ(TargetClassSteps(run, TargetGait::kRun), 12);
  EXPECT_EQ(TargetClassSteps(run, TargetGait::kWalk), 0);
  // A class with steps of its own (a hop's one-foot strides, a bound's together strides) is
  // neither gait.
  for (GaitClass other : {GaitClass::kHop, GaitClass::kBound}) {
    GaitSummary g = walk;
    g.gait = other;
    EXPECT_EQ(TargetClassSteps(g, TargetGait::kAny), 12);
    EXPECT_EQ(TargetClassSteps(g, TargetGait::kWalk), 0);
    EXPECT_EQ(TargetClassSteps(g, TargetGait::kRun), 0);
  }
}

TEST(TargetGait, ASearchForRunnersScoresAWalkerAsEquationOneAndARunnerAsBefore) {
  FitnessDef runs = Staged();
  runs.target_gait = TargetGait::kRun;
  const Evaluation walker = Constructed();
  EXPECT_EQ(Fitness(walker, runs), EquationOne(walker));
  EXPECT_GT(Fitness(walker, Staged()), 5.0 * EquationOne(walker));
  Evaluation runner = Constructed();
  runner.gait.gait = GaitClass::kRun;
  EXPECT_EQ(Fitness(runner, runs), Fitness(walker, Staged()));
  FitnessDef walks = Staged();
  walks.target_gait = TargetGait::kWalk;
  EXPECT_EQ(Fitness(runner, walks), EquationOne(runner));
  // certified_steps likewise: the steps of the other gait count nothing.
  FitnessDef certified;
  certified.function = FitnessFunction::kCertifiedSteps;
  certified.target_gait = TargetGait::kRun;
  EXPECT_EQ(Fitness(walker, certified), 0.0);
  EXPECT_DOUBLE_EQ(Fitness(runner, certified), 12.0 / 1.5);
}

TEST(TargetGait, IsLeftOutOfConfigYamlAtItsDefaultAndRoundTrips) {
  // Left out at `any`, so the config.yaml (and hash) of every earlier run is unchanged and resumes.
  Config c = ParseConfig("fitness:\n  function: staged\n", "c.yaml");
  EXPECT_EQ(ToYaml(c).find("target_gait"), std::string::npos);
  c.fitness.target_gait = TargetGait::kRun;
  EXPECT_NE(ToYaml(c).find("target_gait: run"), std::string::npos);
  EXPECT_EQ(ParseConfig(ToYaml(c), "c.yaml").fitness.target_gait, TargetGait::kRun);
}

Evaluation Measure(const std::string& config_file, const std::string& genome_file, FitnessFunction f) {
  Config c = LoadConfig(SourcePath(config_file));
  c.fitness.function = f;
  return Evaluate(LoadGenome(SourcePath(genome_file), c), c);
}

TEST(StagedFitness, TheReferenceWalkerContractsOntoItsCycle) {
  const Evaluation e = Measure("configs/reference.yaml", "configs/genomes/reference.json", FitnessFunction::kStaged);
  ASSERT_EQ(e.gait.gait, GaitClass::kWalk);
  ASSERT_EQ(e.limit_cycle.period, 1);
  // pdw analyze: period 1, max |multiplier| 0.8227. Its later half's returns are all below the
  // section's resolution (2e-3; they settle at ~5e-4), so it is on its cycle: contraction 0. With the
  // floor at rounding (1e-9) the same returns read 1.10: the jitter of a step-taken section.
  EXPECT_GE(e.limit_cycle.contraction, 0.0);
  EXPECT_LT(e.limit_cycle.contraction, 1.0);
  const Evaluation walking =
      Measure("configs/reference.yaml", "configs/genomes/reference.json", FitnessFunction::kWalking);
  EXPECT_EQ(walking.limit_cycle.contraction, -1.0);  // not measured for eq. 1: its files stay as they were
  EXPECT_FALSE(ToJson(walking).at("limit_cycle").contains("contraction"));
  EXPECT_DOUBLE_EQ(e.fitness, walking.fitness * (1.0 + e.gait.class_steps * StagedReward(e.limit_cycle, 0.02)));
  EXPECT_GT(e.fitness, 5.0 * walking.fitness);
}

TEST(StagedFitness, TheRunnerIsAWheelAndScoresEquationOne) {
  const Evaluation staged = Measure("configs/runner.yaml", "configs/genomes/runner.json", FitnessFunction::kStaged);
  const Evaluation walking = Measure("configs/runner.yaml", "configs/genomes/runner.json", FitnessFunction::kWalking);
  EXPECT_EQ(staged.gait.gait, GaitClass::kRoll);
  EXPECT_EQ(staged.fitness, walking.fitness);
}

// The staged fitness split in two (session 24) gives the bits the one expression gave before it:
// written out here in its old order of operations, so a reordering of either half fails.
TEST(StagedFitness, IsStagedFitnessOfItsOwnBonusBitForBit) {
  Evaluation e = Constructed();
  e.froude = 0.004;
  FitnessDef def = Staged();
  def.staged_froude_min = 0.01;
  const double old = e.distance * (e.steps + def.epsilon) * (1.0 / std::max(e.avg_hip, def.hip_floor)) *
                     std::log1p(1.0 / std::max(e.avg_roll, def.roll_floor)) * std::log1p(e.lifetime) *
                     (1.0 + TargetClassSteps(e.gait, def.target_gait) * StagedReward(e.limit_cycle, def.certified_scale) *
                                FroudeShare(e.froude, def.staged_froude_min, def.staged_froude_power));
  EXPECT_EQ(Fitness(e, def), old);
  EXPECT_DOUBLE_EQ(StagedBonus(e, def), 12 * StagedReward(e.limit_cycle, def.certified_scale) * 0.4);
  EXPECT_EQ(StagedFitness(e, def, 0.0), EquationOne(e));
  e.death = DeathReason::kNonFinite;
  EXPECT_EQ(StagedBonus(e, def), 0.0);
  EXPECT_EQ(StagedFitness(e, def, 3.0), 0.0);
}

/// The life of `genome` in `config` at half its step, fitness.staged_half_step off.
Evaluation AtHalfTheStep(const Genome& genome, Config config) {
  config.world.time_step /= 2;
  config.fitness.staged_half_step = false;
  return Evaluate(genome, config);
}

// fitness.staged_half_step: the smaller of two lives' rewards, the second at half the step. The
// quick job's seed-4 body 17,403 walks a cycle of the 1 ms step grid (certified there; at 0.5 ms a
// life of 11 class steps, tests/refine) and loses most of its reward; the reference walker, an
// orbit of its body at both steps, keeps most of it; a fall keeps eq. 1. Would fail were the second
// life at the config's own step, the larger reward kept, the key ignored, or the rest of the result
// (steps, distance) taken from the second life.
TEST(StagedFitness, AtHalfTheStepTooACycleOfTheStepGridLosesItsReward) {
  Config quick = LoadConfig(SourcePath("configs/quick.yaml"));
  ASSERT_EQ(quick.fitness.function, FitnessFunction::kStaged);
  ASSERT_FALSE(quick.fitness.staged_half_step);
  Config both = quick;
  both.fitness.staged_half_step = true;
  const Genome grid = LoadGenome(SourcePath("tests/refine/data/quick_seed4_body17403.json"), quick);
  const Evaluation at_step = Evaluate(grid, quick), at_half = AtHalfTheStep(grid, quick), judged = Evaluate(grid, both);
  EXPECT_LT(at_half.gait.class_steps, at_step.gait.class_steps);
  EXPECT_LT(StagedBonus(at_half, quick.fitness), 0.5 * StagedBonus(at_step, quick.fitness));
  EXPECT_EQ(judged.fitness, StagedFitness(at_step, quick.fitness, StagedBonus(at_half, quick.fitness)));
  // An observer (a trajectory's result line) sees that fitness, not the first life's alone.
  struct LastResult : SimulationObserver {
    double fitness = -1;
    void OnEnd(const Simulation&, const Evaluation& r) override { fitness = r.fitness; }
  } observer;
  EXPECT_EQ(Evaluate(grid, both, &observer).fitness, judged.fitness);
  EXPECT_EQ(observer.fitness, judged.fitness);
  EXPECT_LT(judged.fitness, 0.5 * at_step.fitness);
  EXPECT_EQ(judged.steps, at_step.steps);
  EXPECT_EQ(judged.distance, at_step.distance);
  EXPECT_EQ(judged.gait.class_steps, at_step.gait.class_steps);

  Config reference = LoadConfig(SourcePath("configs/reference.yaml"));
  reference.fitness.function = FitnessFunction::kStaged;
  Config reference_both = reference;
  reference_both.fitness.staged_half_step = true;
  const Genome walker = LoadGenome(SourcePath("configs/genomes/reference.json"), reference);
  const Evaluation walker_step = Evaluate(walker, reference), walker_half = AtHalfTheStep(walker, reference);
  const double kept = std::min(StagedBonus(walker_step, reference.fitness), StagedBonus(walker_half, reference.fitness));
  EXPECT_EQ(Evaluate(walker, reference_both).fitness, StagedFitness(walker_step, reference.fitness, kept));
  EXPECT_GT(kept, 0.5 * StagedBonus(walker_step, reference.fitness));

  Genome faller = walker;
  faller[Gene::v_ini] = Info(Gene::v_ini).limit_hi;  // launched far too fast: it falls at once
  const Evaluation fall = Evaluate(faller, reference);
  EXPECT_EQ(StagedBonus(fall, reference.fitness), 0.0);
  EXPECT_EQ(Evaluate(faller, reference_both).fitness, fall.fitness);
}

TEST(StagedFitness, TheHalfStepKeyIsLeftOutOfConfigYamlAtItsDefaultAndRefusedBesideAnotherFitness) {
  Config c = Config::Defaults();
  EXPECT_EQ(ToYaml(c).find("staged_half_step"), std::string::npos);
  c.fitness.function = FitnessFunction::kStaged;
  c.fitness.staged_half_step = true;
  const std::string yaml = ToYaml(c);
  EXPECT_NE(yaml.find("staged_half_step: true"), std::string::npos) << yaml;
  EXPECT_EQ(ParseConfig(yaml, "resolved.yaml"), c);
  c.fitness.function = FitnessFunction::kWalking;
  EXPECT_THROW(Validate(c), InputError);
}

}  // namespace
}  // namespace pdw
