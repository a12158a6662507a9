// The "certified_steps" fitness (sim/evaluation.hpp): steps in the body's own gait class times a
// reward for keeping to its limit cycle. Measured on the reference bodies through the one road
// (sim/evaluate.hpp): the walker scores, the runner (a roll) and the flyer (a bouncing ball) do not;
// and on constructed evaluations, term by term.

#include <gtest/gtest.h>

#include <cmath>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "sim/evaluate.hpp"
#include "sim/evaluation.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using testing_support::SourcePath;

/// An evaluation that walked: 12 strides in class, a period-2 cycle whose error is half the scale.
Evaluation Constructed() { return testing_support::ConstructedWalk(); }

FitnessDef Certified() {
  FitnessDef f;
  f.function = FitnessFunction::kCertifiedSteps;
  f.certified_scale = 0.02;
  return f;
}

TEST(CertifiedSteps, IsClassStepsTimesOneOverOnePlusTheOwnPeriodsErrorOverTheScale) {
  // 0.01 / 0.02 is exactly 0.5 in binary, so the formula gives exactly 12 / 1.5 = 8. Period 1's
  // error (0.5) would give 12 / 26, Fig. 6's steps 30 / 1.5.
  EXPECT_EQ(Fitness(Constructed(), Certified()), 8.0);
  EXPECT_EQ(CertifiedReward(Constructed().limit_cycle, 0.02), 1.0 / 1.5);
  // On an exact cycle a step counts whole.
  Evaluation exact = Constructed();
  exact.limit_cycle.return_error[1] = 0.0;
  EXPECT_EQ(Fitness(exact, Certified()), 12.0);
  // A larger scale forgives more: 0.01 / 0.04 = 0.25.
  FitnessDef wide = Certified();
  wide.certified_scale = 0.04;
  EXPECT_EQ(Fitness(Constructed(), wide), 12.0 / 1.25);
}

TEST(CertifiedSteps, IsZeroWithoutClassStepsAPeriodOrANumericallySoundLife) {
  Evaluation roll = Constructed();
  roll.gait.gait = GaitClass::kRoll;
  roll.gait.class_steps = 0;  // what the classifier gives a roll (sim/gait.hpp)
  EXPECT_EQ(Fitness(roll, Certified()), 0.0);
  Evaluation unjudged = Constructed();
  unjudged.limit_cycle.period = 0;
  unjudged.limit_cycle.return_error = {-1.0, -1.0, -1.0};
  EXPECT_EQ(Fitness(unjudged, Certified()), 0.0);
  Evaluation exploded = Constructed();
  exploded.death = DeathReason::kExploded;
  EXPECT_EQ(Fitness(exploded, Certified()), 0.0);
}

TEST(CertifiedSteps, LeavesEquationOneAndTwoAsThePaperWrote) {
  const Evaluation e = Constructed();
  FitnessDef walking;  // the default
  EXPECT_EQ(walking.function, FitnessFunction::kWalking);
  const double eq1 = 2.0 * (30 + walking.epsilon) * (1.0 / 0.5) * std::log1p(1.0 / 0.1) * std::log1p(10.0);
  EXPECT_DOUBLE_EQ(Fitness(e, walking), eq1);
  FitnessDef running;
  running.function = FitnessFunction::kRunning;
  EXPECT_DOUBLE_EQ(Fitness(e, running), eq1 * std::log1p(1.0 / running.froude_target));
}

/// The result of a genome file in a config file's world, under certified_steps.
Evaluation Measure(const std::string& config_file, const std::string& genome_file) {
  Config c = LoadConfig(SourcePath(config_file));
  c.fitness.function = FitnessFunction::kCertifiedSteps;
  return Evaluate(LoadGenome(SourcePath(genome_file), c), c);
}

TEST(CertifiedSteps, TheReferenceWalkerScoresItsCertifiedStrides) {
  const Evaluation e = Measure("configs/reference.yaml", "configs/genomes/reference.json");
  ASSERT_EQ(e.gait.gait, GaitClass::kWalk);
  ASSERT_TRUE(e.limit_cycle.periodic);
  EXPECT_GT(e.fitness, 0.0);
  EXPECT_EQ(e.fitness, e.gait.class_steps / (1.0 + PeriodError(e.limit_cycle) / 0.02));  // the formula, to the bit
  // Its cycle is tight (return error ~5e-4, simulate --json): nearly every stride counts.
  EXPECT_GT(e.fitness, 0.9 * e.gait.class_steps);
}

TEST(CertifiedSteps, TheRunnerAndTheFlyerAreWheelsAndScoreNothing) {
  const Evaluation runner = Measure("configs/runner.yaml", "configs/genomes/runner.json");
  EXPECT_EQ(runner.gait.gait, GaitClass::kRoll);
  EXPECT_GT(runner.steps, 20);  // eq. 1 counts its Fig. 6 steps; certified_steps does not
  EXPECT_EQ(runner.fitness, 0.0);
  const Evaluation flyer =
      Measure("configs/flyer.yaml", "configs/genomes/flyer.json");
  EXPECT_EQ(flyer.gait.gait, GaitClass::kRoll);
  EXPECT_GT(flyer.steps, 0);
  EXPECT_EQ(flyer.fitness, 0.0);
}

}  // namespace
}  // namespace pdw
