// The whole dynamic state can be saved and set back exactly: the gait analysis re-simulates from
// saved points of the Poincaré section and needs the same bits, not nearly the same.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"
#include "sim/simulation.hpp"

namespace pdw {
namespace {

using testing_support::ReferenceConfig;
using testing_support::ReferenceSpec;

constexpr int kWarmUp = 1500;  // 1.5 s: the walker is mid-gait, with contacts and springs loaded
constexpr int kAfter = 2000;

void StepN(Simulation& sim, int n) {
  for (int i = 0; i < n && sim.Step(); ++i) {
  }
}

TEST(SimState, SaveStepRestoreStepIsBitwiseIdentical) {
  const Config c = ReferenceConfig();
  Simulation sim(ReferenceSpec(), c.simulation);
  StepN(sim, kWarmUp);
  const SimState saved = sim.SaveState();
  StepN(sim, kAfter);
  const OdeBodiesState first = sim.bodies();
  const std::string first_result = ToJson(sim.Result(c.fitness)).dump();
  const double first_time = sim.time();
  ASSERT_NE(first, saved.bodies) << "the body must have moved, or the comparison below proves nothing";
  ASSERT_GT(sim.steps(), saved.sensors.counter().steps()) << "steps must be taken after the save";

  sim.RestoreState(saved);
  EXPECT_EQ(sim.time(), saved.snapshot.time);
  EXPECT_EQ(sim.steps(), saved.sensors.counter().steps());
  StepN(sim, kAfter);
  EXPECT_EQ(sim.bodies(), first);
  EXPECT_EQ(sim.time(), first_time);
  EXPECT_EQ(ToJson(sim.Result(c.fitness)).dump(), first_result);
}

TEST(SimState, RestoresIntoAFreshSimulationOfTheSameBody) {
  const Config c = ReferenceConfig();
  Simulation a(ReferenceSpec(), c.simulation);
  StepN(a, kWarmUp);
  const SimState saved = a.SaveState();
  StepN(a, kAfter);

  Simulation b(ReferenceSpec(), c.simulation);
  b.RestoreState(saved);
  StepN(b, kAfter);
  EXPECT_EQ(b.bodies(), a.bodies());
  EXPECT_EQ(ToJson(b.Result(c.fitness)).dump(), ToJson(a.Result(c.fitness)).dump());
}

TEST(SimState, RestoringBringsADeadBodyBackToLife) {
  Config c = ReferenceConfig();
  c.simulation.max_time = 2.0;
  Simulation sim(ReferenceSpec(), c.simulation);
  StepN(sim, 500);
  const SimState saved = sim.SaveState();
  sim.Run();
  ASSERT_FALSE(sim.alive());
  sim.RestoreState(saved);
  EXPECT_TRUE(sim.alive());
  EXPECT_DOUBLE_EQ(sim.time(), 0.5);
  EXPECT_TRUE(sim.Step());
}

TEST(SimState, SavingChangesTheLifeByRoundingAtMost) {
  // Saving renormalises the quaternions (see Simulation::SaveState): the walker on its stable limit
  // cycle forgets a change in the last bit. Observed: the 4.3 m distances differ by 4e-15 m;
  // the tolerance is far above that and far below any change of gait.
  const Config c = ReferenceConfig();
  Simulation plain(ReferenceSpec(), c.simulation);
  plain.Run();
  Simulation saved(ReferenceSpec(), c.simulation);
  StepN(saved, kWarmUp);
  (void)saved.SaveState();
  saved.Run();
  const Evaluation a = plain.Result(c.fitness), b = saved.Result(c.fitness);
  EXPECT_EQ(a.steps, b.steps);
  EXPECT_EQ(a.death, b.death);
  EXPECT_NEAR(a.distance, b.distance, 1e-9);
}

}  // namespace
}  // namespace pdw
