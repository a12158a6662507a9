// evolution.certify_top: the certificate (refine/champion_certification.hpp) on bodies whose gait
// is known (the reference walker: period 1, max |multiplier| 0.8227, docs/analysis.md), the
// candidates the run loop offers (evo/evolution.hpp, CertificationCandidates), and the run loop
// making the fittest certified candidate the champion.

#include "refine/champion_certification.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "evo/evolution.hpp"
#include "evo/evolve_fixtures.hpp"
#include "sim/evaluate.hpp"
#include "sim/sim_fixtures.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

using testing_support::ReferenceConfig;
using testing_support::ReferenceGenome;

TEST(ChampionCertification, CertifiesTheReferenceWalker) {
  const Config c = ReferenceConfig();
  const WalkerAnalysis a = CertifyingAnalysis(ReferenceGenome(c), c);
  EXPECT_TRUE(IsCertifiedChampion(a, TargetGait::kAny));
  EXPECT_TRUE(IsCertifiedChampion(a, TargetGait::kWalk));
  // A search for runners does not certify a walker, however stable its cycle.
  EXPECT_FALSE(IsCertifiedChampion(a, TargetGait::kRun));
  EXPECT_NE(CertificationSummary(a, TargetGait::kRun).find("not certified"), std::string::npos);
  EXPECT_EQ(a.fixed_point.period, 1);
  EXPECT_NEAR(a.floquet.max_abs, 0.8227, 1e-3);
  EXPECT_FALSE(a.robustness.has_value()) << "certification skips the robustness estimates";
  EXPECT_NE(CertificationSummary(a, TargetGait::kAny).find("walk, "), std::string::npos)
      << CertificationSummary(a, TargetGait::kAny);
}

// The certify hook analyses on the backend's threads (EvaluationBackend::LocalThreads): the
// simulated stride map is called from two threads at once, and the analysis must not change by a
// bit. Would fail were the stride map's state shared between calls (a reused ODE world, a cached
// trajectory) or the Jacobian's returns assembled in the order the threads finished.
TEST(ChampionCertification, TheAnalysisOnTwoThreadsIsTheSameBitsAsOnOne) {
  const Config c = ReferenceConfig();
  const WalkerAnalysis one = CertifyingAnalysis(ReferenceGenome(c), c, 1);
  const WalkerAnalysis two = CertifyingAnalysis(ReferenceGenome(c), c, 2);
  ASSERT_TRUE(IsCertified(one));
  EXPECT_EQ(ToJson(two).dump(), ToJson(one).dump());
}

// evolution.certify_half_step: the reference walker's orbit is the body's (certified at 1 and 0.5
// ms), the quick job's seed-4 walkers' are the step grid's (certified at 1 ms only; docs/search.md).
// Would fail were the half-step judgement not made, made at the same step, or its verdict ignored.
TEST(ChampionCertification, AtHalfTheStepTooTheReferenceWalkerStaysAndTheQuickJobsSeedFourGoes) {
  Config reference = ReferenceConfig();
  reference.evolution.certify_half_step = true;
  std::vector<std::string> log;
  EXPECT_TRUE(CertifyChampion(ReferenceGenome(reference), reference, &log));
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[1].rfind("at half the step: walk, ", 0), 0u) << log[1];

  Config quick = LoadConfig(testing_support::SourcePath("configs/quick.yaml"));
  quick.evolution.certify_half_step = false;  // quick.yaml asks for it since session 11,
  quick.evolution.certify_quarter_step = false;  // and for this since session 24
  const auto body = [&](const char* file) {
    return LoadGenome(testing_support::SourcePath(std::string("tests/refine/data/") + file), quick);
  };
  const Genome walker = body("quick_seed4_body13797.json");
  log.clear();
  EXPECT_TRUE(CertifyChampion(walker, quick, &log)) << "certified at the search's step";
  EXPECT_EQ(log.size(), 1u) << "no second judgement without the option";

  // With the option its life at 0.5 ms is judged first: 22 class steps, but it keeps to no cycle
  // (return error 0.0623 at period 1, the tolerance is 0.02), so no orbit is searched at either
  // step. Would fail were the life judged after Newton (two lines) or its cycle not asked for.
  quick.evolution.certify_half_step = true;
  log.clear();
  EXPECT_FALSE(CertifyChampion(walker, quick, &log));
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0],
            "at half the step: walk, 22 class steps, its life keeps to no cycle of period 1 or 2 within 0.02 "
            "(period 1: 0.0623), not certified");

  // Body 17403 of the same run: certified at 1 ms, but at 0.5 ms its life has 11 class steps, too
  // few for any certificate.
  const Genome short_at_half = body("quick_seed4_body17403.json");
  quick.evolution.certify_half_step = false;
  log.clear();
  EXPECT_TRUE(CertifyChampion(short_at_half, quick, &log));
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("max |multiplier| 0.896, certified"), std::string::npos) << log[0];
  quick.evolution.certify_half_step = true;
  log.clear();
  EXPECT_FALSE(CertifyChampion(short_at_half, quick, &log));
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], "at half the step: walk, 11 class steps, too few to certify, not certified");

  // Body 15091: its life at 0.5 ms keeps to period 1 (within 0.0146), so both orbits are searched;
  // certified at 1 ms (0.8584), unstable at 0.5 ms (1.089). Would fail were a life on a cycle taken
  // for a certificate, or the orbit at half the step not searched.
  log.clear();
  EXPECT_FALSE(CertifyChampion(body("quick_seed4_body15091.json"), quick, &log));
  ASSERT_EQ(log.size(), 2u);
  EXPECT_NE(log[0].find("period 1, max |multiplier| 0.8584, certified"), std::string::npos) << log[0];
  EXPECT_EQ(log[1].rfind("at half the step: walk, 27 class steps, period 1, max |multiplier| 1.089, not certified", 0),
            0u)
      << log[1];
}

// Seed 1's body 3313: at 0.5 ms there are two period-1 orbits near its gait. Newton from the
// half-step life finds a stable one (0.9076); continued from the 1 ms orbit it finds an unstable
// one (3.298), and that is the 1 ms orbit's continuation. The certify hook refuses the body before
// that (its life at 0.5 ms keeps to no cycle: 0.0229 at period 2), so the continuation is asked
// directly. Would fail were the half-step orbit searched from the life instead of continued.
TEST(ChampionCertification, AtHalfTheStepTheOrbitIsContinuedNotSearchedAfresh) {
  Config quick = LoadConfig(testing_support::SourcePath("configs/quick.yaml"));
  const Genome two_orbits =
      LoadGenome(testing_support::SourcePath("tests/refine/data/quick_seed1_body3313.json"), quick);
  std::vector<std::string> log;
  EXPECT_FALSE(CertifyChampion(two_orbits, quick, &log));
  ASSERT_EQ(log.size(), 1u);
  EXPECT_NE(log[0].find("keeps to no cycle of period 1 or 2 within 0.02 (period 2: 0.0229)"), std::string::npos)
      << log[0];

  const WalkerAnalysis a = CertifyingAnalysis(two_orbits, quick);
  ASSERT_TRUE(IsCertifiedChampion(a, TargetGait::kAny));
  EXPECT_NE(CertificationSummary(a, TargetGait::kAny).find("period 1, max |multiplier| 0.857, certified"),
            std::string::npos);
  WalkerAnalysisOptions options;
  options.robustness = false;
  options.periods = {1, 2};
  const WalkerAnalysis half = AnalyzeAtHalfTheStep(two_orbits, quick, a, options);
  EXPECT_NE(CertificationSummary(half, TargetGait::kAny).find("period 1, max |multiplier| 3.298, not certified"),
            std::string::npos)
      << CertificationSummary(half, TargetGait::kAny);
  EXPECT_FALSE(CertifiedAtBothSteps(a, half));
}

// A runner search's candidate whose life at half the step is another gait: session 14's planar
// MAP-Elites search with the swing foot let through (docs/search.md), seed 2's body 5170, a skip
// at 0.5 ms (a hop of 30 class steps before the class skip). Its steps are not a run's, which the
// log must say rather than "too few"; and no orbit is searched (one line). Would fail were the
// skip's steps counted for a runner, or a skip called a hop.
TEST(ChampionCertification, AHalfStepLifeOfAnotherGaitIsRefusedAsThatGait) {
  const Config runner =
      LoadConfig(testing_support::SourcePath("configs/experiments/runner_map_elites_planar_free_swing.yaml"));
  const Genome skipper =
      LoadGenome(testing_support::SourcePath("tests/refine/data/planar_runner_seed2_body5170.json"), runner);
  std::vector<std::string> log;
  EXPECT_FALSE(CertifyChampion(skipper, runner, &log));
  ASSERT_EQ(log.size(), 1u);
  EXPECT_EQ(log[0], "at half the step: skip, 57 class steps, not a run, not certified");
}

// CertifyChampion's verdict on a body its config certifies at both steps (certify_half_step), and
// its two log lines: the one at the config's step beginning `at_step`, the one at half of it
// `at_half` (after "at half the step: ").
void ExpectCertifiedAtBothSteps(const Genome& body, const Config& config, const std::string& at_step,
                                const std::string& at_half) {
  ASSERT_TRUE(config.evolution.certify_half_step);
  std::vector<std::string> log;
  EXPECT_TRUE(CertifyChampion(body, config, &log));
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].rfind(at_step, 0), 0u) << log[0];
  EXPECT_EQ(log[1].rfind("at half the step: " + at_half, 0), 0u) << log[1];
}

// The first certified runner (configs/genomes/runner_planar.json, session 19; docs/search.md, "A
// certified runner"): in its search's world (the plane, the swing foot let through) it is certified
// as a runner at both time steps, on an orbit whose own stride is a running one, and a search for
// walkers does not take it. Would fail were its strides read as walking, skipping or hopping (its
// flight is 54 ms a step with the feet at most 3 mm up, against the 2.5 mm and 2% of the stride
// that make a flight airborne), the orbit at half the step not continued from the search's, or a
// runner certified for a walker search.
TEST(ChampionCertification, ThePlanarRunnerIsCertifiedAtBothStepsAsARunnerOnly) {
  Config runner = LoadConfig(testing_support::SourcePath("configs/experiments/runner_ga_planar_free_swing.yaml"));
  const Genome body = LoadGenome(testing_support::SourcePath("configs/genomes/runner_planar.json"), runner);
  ASSERT_EQ(runner.fitness.target_gait, TargetGait::kRun);
  ExpectCertifiedAtBothSteps(body, runner, "run, 20 class steps, period 1, max |multiplier| 0.5221, certified",
                             "run, 23 class steps, period 1, max |multiplier| 0.5311, certified");

  const WalkerAnalysis a = CertifyingAnalysis(body, runner);
  EXPECT_EQ(a.orbit_strides, std::vector<StrideKind>{StrideKind::kRunning});

  runner.fitness.target_gait = TargetGait::kWalk;
  EXPECT_FALSE(CertifyChampion(body, runner));
}

// The first certified runner in 3D (configs/genomes/runner_3d.json, session 28; docs/search.md,
// "Why no runner in 3D"): roll and yaw free, on wide feet (body.foot_width 0.3 m), it is certified
// as a runner at both time steps; the same genes on sphere feet fall over (`arm_touched` at 1.4 s). Would
// fail were the wide feet laid out, weighed or touched other than as a capsule along the hip axis
// (the stride map's foot heights read the rotated piece too), or the orbit at half the step not
// continued from the search's.
TEST(ChampionCertification, TheWideFootRunnerIsCertifiedAtBothStepsIn3D) {
  Config runner = LoadConfig(testing_support::SourcePath("configs/experiments/runner_ga_wide_feet_overlapping.yaml"));
  ASSERT_FALSE(runner.body.planar);
  const Genome body = LoadGenome(testing_support::SourcePath("configs/genomes/runner_3d.json"), runner);
  ExpectCertifiedAtBothSteps(body, runner, "run, 23 class steps, period 1, max |multiplier| 0.9071, certified",
                             "run, 26 class steps, period 1, max |multiplier| 0.8936, certified");
  runner.body.foot_width = 0.0;
  const Evaluation on_spheres = Evaluate(body, runner);
  EXPECT_EQ(on_spheres.gait.gait, GaitClass::kFall);
  EXPECT_LT(on_spheres.lifetime, 2.0);
}

// The strict search's runner (configs/genomes/runner_planar_strict.json): with the feet's lift
// clearance at 2 mm a stance foot that comes back is a second landing, and this body has none; it is
// certified as a runner there, at both steps, and is a run at the default 5 mm too. Would fail were
// the config's lift clearance not reaching the touch detector or the stride map (the bouncing
// runner above is a skip at 2 mm), or the orbit at half the step not continued.
TEST(ChampionCertification, TheStrictSearchsRunnerIsCertifiedWithATwoMillimetreLiftClearance) {
  const Config strict =
      LoadConfig(testing_support::SourcePath("configs/experiments/runner_ga_planar_free_swing_strict.yaml"));
  ASSERT_DOUBLE_EQ(strict.simulation.lift_clearance, 0.002);
  const Genome body = LoadGenome(testing_support::SourcePath("configs/genomes/runner_planar_strict.json"), strict);
  ExpectCertifiedAtBothSteps(body, strict, "run, 34 class steps, period 1, max |multiplier| 0.8284, certified",
                             "run, 36 class steps, period 1, max |multiplier| 0.9321, certified");

  const Config loose = LoadConfig(testing_support::SourcePath("configs/experiments/runner_ga_planar_free_swing.yaml"));
  EXPECT_EQ(Evaluate(body, loose).gait.gait, GaitClass::kRun);
  const Genome bouncer = LoadGenome(testing_support::SourcePath("configs/genomes/runner_planar.json"), strict);
  EXPECT_EQ(Evaluate(bouncer, strict).gait.gait, GaitClass::kSkip);
}

// Section IV's last step checked: the walker (`walker_file`, found by `walking_config` from the
// runner's body) and the runner (`runner_file` in `running_config`) are one body, the walk on a
// gentler slope; the walk is certified at both steps with the log lines `at_step` and `at_half`, and
// not as a run.
void ExpectOneBodyThatRunsAndWalks(const std::string& walking_config, const std::string& running_config,
                                   const std::string& walker_file, const std::string& runner_file,
                                   const std::string& at_step, const std::string& at_half) {
  const Config walking = LoadConfig(testing_support::SourcePath(walking_config));
  const Config running = LoadConfig(testing_support::SourcePath(running_config));
  const Genome walker = LoadGenome(testing_support::SourcePath(walker_file), walking);
  const Genome runner = LoadGenome(testing_support::SourcePath(runner_file), running);
  for (std::size_t g = 0; g < kGeneCount; ++g) {
    if (BaseGenomeFixes(static_cast<Gene>(g))) {
      EXPECT_EQ(walker.values[g], runner.values[g]) << kGenes[g].name;
    }
  }
  EXPECT_LT(walker.values[Index(Gene::slope)], runner.values[Index(Gene::slope)]);
  ASSERT_EQ(walking.fitness.target_gait, TargetGait::kWalk);
  ExpectCertifiedAtBothSteps(walker, walking, at_step, at_half);
  Config for_runners = walking;
  for_runners.fitness.target_gait = TargetGait::kRun;
  EXPECT_FALSE(CertifyChampion(walker, for_runners));
}

// Section IV's last step with the planar runner (docs/experiments.md): its body frozen, the launch and
// incline evolved for walking (configs/experiments/versatility_runner_planar_walking.yaml) gave
// configs/genomes/runner_planar_walking.json, the same 17 body genes bit for bit, which is certified
// as a walker at both steps on 6.4 degrees. Would fail were the two files different bodies, or the
// walk not certified (or certified in a search for runners).
TEST(ChampionCertification, TheRunnersBodyAlsoWalksCertifiedOnAnotherSlope) {
  ExpectOneBodyThatRunsAndWalks("configs/experiments/versatility_runner_planar_walking.yaml",
                                "configs/experiments/runner_ga_planar_free_swing.yaml",
                                "configs/genomes/runner_planar_walking.json", "configs/genomes/runner_planar.json",
                                "walk, 25 class steps, period 1, max |multiplier| 0.3879, certified",
                                "walk, 25 class steps, period 1, max |multiplier| 0.3947, certified");
}

// The same step in 3D (session 28, docs/experiments.md "One body that runs and walks in 3D"): the
// 3D runner's body frozen, its launch and incline evolved for walking
// (configs/experiments/versatility_runner_3d_walking.yaml) gave configs/genomes/runner_3d_walking.json,
// certified as a walker at both steps on 7.1 degrees. Would fail were the two files different
// bodies, or the walk not certified (or certified in a search for runners).
TEST(ChampionCertification, TheRunnersBodyAlsoWalksCertifiedOnAnotherSlopeIn3D) {
  ASSERT_FALSE(LoadConfig(testing_support::SourcePath("configs/experiments/versatility_runner_3d_walking.yaml")).body.planar);
  ExpectOneBodyThatRunsAndWalks("configs/experiments/versatility_runner_3d_walking.yaml",
                                "configs/experiments/runner_ga_wide_feet_overlapping.yaml",
                                "configs/genomes/runner_3d_walking.json", "configs/genomes/runner_3d.json",
                                "walk, 27 class steps, period 1, max |multiplier| 0.984, certified",
                                "walk, 27 class steps, period 1, max |multiplier| 0.9764, certified");
}

// The walker of the paper's own setting (configs/genomes/paper_walker.json, session 20; docs/benchmarks.md,
// "The GA on the staged fitness in Table I's world"): Table I's genes and ranges, a resting start
// on 25 degrees, found by the paper's GA on the staged fitness. Its config evolves neither the
// launch speed nor the slope, and it is certified as a walker at both steps. Would fail were the
// paper setting's start not at rest, the body's orbit lost (a change to the contact, the body or
// the section), or the orbit at half the step not continued.
TEST(ChampionCertification, ThePaperSettingsWalkerIsCertifiedAtBothStepsFromRestOnTwentyFiveDegrees) {
  const Config paper = LoadConfig(testing_support::SourcePath("configs/experiments/search_ga-staged_paper.yaml"));
  for (const Gene g : {Gene::v_ini, Gene::omega_ini, Gene::slope}) EXPECT_FALSE(paper.genes[Index(g)].evolve);
  ASSERT_DOUBLE_EQ(paper.world.slope_deg, 25);
  const Genome body = LoadGenome(testing_support::SourcePath("configs/genomes/paper_walker.json"), paper);
  EXPECT_EQ(ApplyFixedGenes(body, paper).values[Index(Gene::v_ini)], 0);
  ExpectCertifiedAtBothSteps(body, paper, "walk, 30 class steps, period 1, max |multiplier| 0.7123, certified",
                             "walk, 30 class steps, period 1, max |multiplier| 0.7719, certified");
}

// evolution.certify_quarter_step: the half-step certificate asked again one halving down (0.5
// against 0.25 ms). Body 7,372 of the paper setting's Froude-floor run, seed 3 (session 21), is
// certified at 1 and 0.5 ms, but its life at 0.25 ms keeps to no cycle; the paper setting's walker
// keeps its orbit at all three steps (docs/benchmarks.md, session 23). Would fail were the quarter
// step not asked, asked at the config's own or half step, or its verdict ignored.
TEST(ChampionCertification, AtAQuarterOfTheStepThePaperWalkerStaysAndAGridCycleGoes) {
  Config froude = LoadConfig(testing_support::SourcePath("configs/experiments/search_ga-staged-froude_paper.yaml"));
  ASSERT_TRUE(froude.evolution.certify_half_step);
  const Genome grid_cycle =
      LoadGenome(testing_support::SourcePath("tests/refine/data/paper_froude_seed3_body7372.json"), froude);
  std::vector<std::string> log;
  EXPECT_TRUE(CertifyChampion(grid_cycle, froude, &log)) << "certified at 1 and 0.5 ms";
  ASSERT_EQ(log.size(), 2u);
  froude.evolution.certify_quarter_step = true;
  log.clear();
  EXPECT_FALSE(CertifyChampion(grid_cycle, froude, &log));
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[2].rfind("one halving down (0.0005 s): at half the step: walk, ", 0), 0u) << log[2];
  EXPECT_NE(log[2].find("its life keeps to no cycle of period 1 or 2 within 0.02"), std::string::npos) << log[2];

  Config paper = LoadConfig(testing_support::SourcePath("configs/experiments/search_ga-staged_paper.yaml"));
  paper.evolution.certify_quarter_step = true;
  log.clear();
  EXPECT_TRUE(CertifyChampion(LoadGenome(testing_support::SourcePath("configs/genomes/paper_walker.json"), paper),
                              paper, &log));
  // The orbit at 0.5 ms is continued to 0.25 ms, not searched afresh: one more line, not two.
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[2].rfind("one halving down (0.0005 s): at half the step: walk, ", 0), 0u) << log[2];
  EXPECT_NE(log[2].find("period 1, max |multiplier| 0.7209, certified"), std::string::npos) << log[2];
}

// The paper setting with contacts four times softer (configs/experiments/search_ga-staged-soft_paper.yaml,
// world.contact_stiffness 5e4 N/m; session 25, docs/benchmarks.md "Softer contacts in the paper
// setting"), where the search certifies walkers at three steps on 4 of seeds 1 to 5: its seed-5
// walker, configs/genomes/paper_walker_soft.json, is certified by that config's own certificate at
// 1, 0.5 and 0.25 ms, and under the default contacts (2e5 N/m) the same body stands. Would fail
// were world.contact_stiffness not read (or read at another step), the quarter step not asked,
// or the body's orbit lost.
TEST(ChampionCertification, ThePaperWalkerOfSofterContactsIsCertifiedAtThreeStepsAndStandsOnTheHardOnes) {
  Config soft = LoadConfig(testing_support::SourcePath("configs/experiments/search_ga-staged-soft_paper.yaml"));
  ASSERT_DOUBLE_EQ(soft.world.contact_stiffness, 5.0e4);
  ASSERT_TRUE(soft.evolution.certify_quarter_step);
  for (const Gene g : {Gene::v_ini, Gene::omega_ini, Gene::slope}) EXPECT_FALSE(soft.genes[Index(g)].evolve);
  const Genome body = LoadGenome(testing_support::SourcePath("configs/genomes/paper_walker_soft.json"), soft);
  std::vector<std::string> log;
  EXPECT_TRUE(CertifyChampion(body, soft, &log));
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[0], "walk, 34 class steps, period 1, max |multiplier| 0.6978, certified");
  EXPECT_EQ(log[1], "at half the step: walk, 34 class steps, period 1, max |multiplier| 0.8522, certified");
  EXPECT_EQ(log[2], "one halving down (0.0005 s): at half the step: walk, 33 class steps, period 1, max |multiplier| 0.896, certified");

  Config hard = soft;
  hard.world.contact_stiffness = WorldDef{}.contact_stiffness;
  const Evaluation stands = Evaluate(body, hard);
  EXPECT_EQ(stands.gait.gait, GaitClass::kStand) << "the walk is the soft contact's";
  EXPECT_FALSE(CertifyChampion(body, hard));
}

// The free setting on the same contacts, searched by MAP-Elites over duty factor against Froude number
// (configs/experiments/search_map-elites-staged-soft_free.yaml; session 26): its seed-3 walker,
// configs/genomes/walker_free_soft.json, is certified at 1, 0.5 and 0.25 ms and, unlike the shuffles
// of Table I's world (steps of 1 to 9 cm), walks with steps of 18 cm at Froude 0.12. Would fail were
// the orbit lost, the step length or the Froude number measured otherwise, or the slope gene not
// read from the genome (its world's default incline is 25 degrees, the body's 4).
TEST(ChampionCertification, TheFreeWalkerOfSofterContactsTakesLongStepsOnACertifiedCycle) {
  const Config free = LoadConfig(testing_support::SourcePath("configs/experiments/search_map-elites-staged-soft_free.yaml"));
  ASSERT_DOUBLE_EQ(free.world.contact_stiffness, 5.0e4);
  ASSERT_TRUE(free.evolution.certify_quarter_step);
  const Genome body = LoadGenome(testing_support::SourcePath("configs/genomes/walker_free_soft.json"), free);
  const Evaluation e = Evaluate(body, free);
  EXPECT_EQ(e.gait.gait, GaitClass::kWalk);
  EXPECT_EQ(e.death, DeathReason::kTimeout);
  EXPECT_GT(e.gait.step_length, 0.15);
  EXPECT_GT(e.froude, 0.1);
  EXPECT_GT(e.distance, 15.0);
  std::vector<std::string> log;
  EXPECT_TRUE(CertifyChampion(body, free, &log));
  ASSERT_EQ(log.size(), 3u);
  EXPECT_EQ(log[0], "walk, 44 class steps, period 1, max |multiplier| 0.9817, certified");
  EXPECT_EQ(log[1], "at half the step: walk, 44 class steps, period 1, max |multiplier| 0.971, certified");
  EXPECT_EQ(log[2], "one halving down (0.0005 s): at half the step: walk, 43 class steps, period 1, max |multiplier| 0.9764, certified");
}

TEST(ChampionCertification, RefusesAFallerAndAWalkerCutShortOfTwentySteps) {
  Config c = ReferenceConfig();
  Genome faller = ReferenceGenome(c);
  faller[Gene::v_ini] = Info(Gene::v_ini).limit_hi;  // launched far too fast: it falls at once
  EXPECT_FALSE(IsCertifiedChampion(CertifyingAnalysis(faller, c), TargetGait::kAny));
  // The same stable orbit, but a life of ~10 double steps: below the certificate's 20.
  c.simulation.max_time = 8;
  const WalkerAnalysis shortlived = CertifyingAnalysis(ReferenceGenome(c), c);
  EXPECT_LT(shortlived.evaluation.gait.class_steps, kCertifiedMinClassSteps);
  EXPECT_FALSE(IsCertifiedChampion(shortlived, TargetGait::kAny));
}

Individual Body(std::int64_t id, double fitness, int class_steps, double gene0) {
  Individual ind;
  ind.id = id;
  ind.genome[static_cast<Gene>(0)] = gene0;
  ind.result.fitness = fitness;
  ind.result.gait.class_steps = class_steps;
  return ind;
}

TEST(CertificationCandidates, TheChampionThenTheLastGenerationByFitnessDistinctAndLongEnough) {
  RunState s;
  s.champion = Body(3, 50, 30, 0.1);
  s.population = {Body(10, 5, 25, 0.2), Body(11, 50, 30, 0.1) /* the champion's genome again */,
                  Body(12, 40, 19, 0.3) /* too few class steps */, Body(13, 20, 21, 0.4), Body(14, 20, 40, 0.5)};
  std::vector<std::int64_t> ids;
  for (const Individual* c : CertificationCandidates(s, 10, TargetGait::kAny)) ids.push_back(c->id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{3, 13, 14, 10}));  // a tie keeps population order
  ids.clear();
  for (const Individual* c : CertificationCandidates(s, 2, TargetGait::kAny)) ids.push_back(c->id);
  EXPECT_EQ(ids, (std::vector<std::int64_t>{3, 13}));
}

/// The reference walker's body with its launch evolved: a population of walkers and fallers.
Config LaunchSearch(int certify_top) {
  // Every gene within 1% of the reference walker's value, so most bodies walk.
  Config c = testing_support::NearTheReferenceWalker({Gene::v_ini, Gene::theta_ini}, 0.01);
  c.evolution.generations = 2;
  c.evolution.certify_top = certify_top;
  return c;
}

TEST(CertifiedChampion, TheRunLoopMakesTheFittestCertifiedCandidateTheChampion) {
  const fs::path root = testing_support::ScratchRoot("pdw_certify_test");
  std::atomic<bool> stop{false};
  ThreadBackend threads(2);
  // Without certification: the fittest ever.
  const EvolveOutcome plain = Evolve(LaunchSearch(0), {(root / "plain").string(), 2, false}, threads, stop,
                                     {{}, {}, [](const Individual&) -> bool { ADD_FAILURE() << "called"; return true; }});
  ASSERT_TRUE(plain.state.champion);
  // A stand-in certificate that refuses the first candidate: the second becomes the champion.
  std::vector<std::int64_t> asked;
  const Config c = LaunchSearch(4);
  const EvolveOutcome r = Evolve(c, {(root / "certified").string(), 2, false}, threads, stop,
                                 {{}, {}, [&](const Individual& ind) {
                                    asked.push_back(ind.id);
                                    return asked.size() == 2;
                                  }});
  const std::vector<const Individual*> expected = CertificationCandidates(plain.state, 4, TargetGait::kAny);
  ASSERT_GE(expected.size(), 2u) << "the launch search must hold two distinct walkers of 20 steps";
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[0], plain.state.champion->id);
  EXPECT_EQ(asked[1], expected[1]->id);
  EXPECT_EQ(r.state.champion->id, expected[1]->id);
  EXPECT_LT(r.state.champion->result.fitness, plain.state.champion->result.fitness);
  // What the run wrote is that champion.
  const std::string champion = testing_support::ReadFile(root / "certified" / "champion.json");
  EXPECT_NE(champion.find("\"id\": " + std::to_string(expected[1]->id)), std::string::npos) << champion;
  fs::remove_all(root);
}

}  // namespace
}  // namespace pdw
