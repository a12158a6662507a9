// The champion's gait on the report page (reports/champion_gait.hpp): the figures' data against the
// life they come from, the limit cycle against the walker analysis's documented numbers for the
// reference walker, and the bifurcation diagram taken from a sweep that pdw analyze left.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "core/input_error.hpp"
#include "champion_gait_support.hpp"
#include "report_test_support.hpp"
#include "reports/champion_gait.hpp"
#include "reports/report.hpp"
#include "reports/synthetic_run.hpp"
#include "sim/evaluate.hpp"

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

TEST(ChampionGait, ReferenceWalkerIsTheCertifiedPeriodOneWalkThatAnalyzeFinds) {
  const SyntheticChampion ref = ReferenceWalker();
  ChampionBody body;
  body.title = "reference";
  body.genome = ref.genome;
  body.config = ref.config;
  const ChampionGait g = AnalyzeChampion(body);
  EXPECT_EQ(g.gait_class, "walk");
  EXPECT_TRUE(g.converged);
  EXPECT_EQ(g.period, 1);
  // docs/gaits.md and docs/analysis.md: max |multiplier| 0.8227 (pdw analyze, same options).
  EXPECT_NEAR(g.max_abs, 0.8227, 5e-4);
  EXPECT_TRUE(g.certified);
  // docs/analysis.md: certified at half the step too (0.7474 at 0.5 ms).
  EXPECT_TRUE(g.half_step_analysed);
  EXPECT_TRUE(g.half_certified);
  EXPECT_NE(g.half_verdict.find("0.7474"), std::string::npos) << g.half_verdict;
  const AnalysisFigureData& d = g.figures;
  ASSERT_FALSE(d.multipliers.empty());
  EXPECT_NEAR(std::abs(d.multipliers[0]), g.max_abs, 1e-12);
  EXPECT_NEAR(d.fixed_value, d.returns.back(), 1e-3) << "the life settles on the orbit";
  EXPECT_FALSE(d.bifurcation.Any());
}

// The orbit certified at both steps, but the life at half the step held to a cycle it cannot keep
// to: with a tolerance of 1e-12 no life "repeats", while Newton's orbit and multipliers do not read
// the tolerance. The page's third case, in its words. Would fail were CertifiedAtBothSteps not to
// ask the life, half_orbit_certified to ask it, or the page to call the orbit the step grid's.
TEST(ChampionGait, AnOrbitWhoseLifeDoesNotKeepToItIsNotCertifiedAtBothStepsOnThePage) {
  SyntheticChampion ref = ReferenceWalker();
  ref.config.simulation.limit_cycle_tolerance = 1e-12;
  const fs::path run = FreshDir("life_off_report") / "run";
  WriteSyntheticRun(run.string(), {8, 3, 5, 25.0, true}, ref);
  ReportOptions options;
  options.render = false;
  BuildReport({run.string()}, (run.parent_path() / "report").string(), options);
  const std::string html = ReadText(run.parent_path() / "report" / "index.html");
  const std::size_t row = html.find("at 0.001 s only: at 0.0005 s, walk: a period-1 limit cycle, stable");
  ASSERT_NE(row, std::string::npos) << html.substr(html.find("certified"), 300);
  EXPECT_NE(html.find("0.7474", row), std::string::npos);
  EXPECT_NE(html.find("but the body&#39;s life there does not keep to it", row), std::string::npos)
      << html.substr(row, 300);
}

// The planar runner search's period-2 body (tests/walker_analysis/data/planar_period2.*): certified
// at the run's 1 ms, no orbit at 0.5 ms (docs/search.md). The page must not call it certified
// outright. Would fail were the half-step analysis skipped, made at the run's own step, or its
// verdict left off the page.
TEST(ChampionGait, AnOrbitOfTheStepGridIsCertifiedAtTheRunsStepOnlyOnThePage) {
  const Config c = LoadConfig(kSrc + "/tests/walker_analysis/data/planar_period2.yaml");
  const Genome genome = LoadGenome(kSrc + "/tests/walker_analysis/data/planar_period2.json", c);
  const fs::path run = FreshDir("grid_report") / "planar_run";
  WriteSyntheticRun(run.string(), {8, 3, 5, 25.0, true}, SyntheticChampion{c, genome});
  ReportOptions options;
  options.render = false;
  BuildReport({run.string()}, (run.parent_path() / "report").string(), options);
  const std::string html = ReadText(run.parent_path() / "report" / "index.html");
  EXPECT_NE(html.find("at 0.001 s only, an orbit of the step grid: at 0.0005 s, skip: "), std::string::npos)
      << html.substr(html.find("certified"), 300);
}

// A run whose certificate asked a quarter of the step (evolution.certify_quarter_step): the page
// judges there too. paper_walker.json keeps its orbit at 0.25 ms; body 7,372 of session 21's
// Froude-floor search (seed 3) is certified at 1 and 0.5 ms and its life at 0.25 ms keeps to no
// cycle (both as `pdw analyze --quarter-step` finds them, tests/cli/analyze_command_test.cpp).
// Would fail were the quarter step skipped, made at the half step again, or an orbit lost there
// still called the body's.
TEST(ChampionGait, UnderTheQuarterStepCertificateThePageJudgesAtThreeSteps) {
  const fs::path dir = FreshDir("quarter_report");
  const auto run = [&](const char* name, const std::string& config, const std::string& genome, bool quarter) {
    Config c = LoadConfig(kSrc + config);
    c.evolution.certify_half_step = true;
    c.evolution.certify_quarter_step = quarter;
    WriteSyntheticRun((dir / name).string(), {8, 3, 5, 25.0, true}, SyntheticChampion{c, LoadGenome(kSrc + genome, c)});
    return (dir / name).string();
  };
  const std::string walker = run("walker", "/configs/experiments/search_ga-staged_paper.yaml", "/configs/genomes/paper_walker.json", true);
  const std::string grid = run("grid", "/configs/experiments/search_ga-staged-froude_paper.yaml",
                               "/tests/refine/data/paper_froude_seed3_body7372.json", true);
  // The same walker from a run whose certificate asked two steps only: the page judges it at two,
  // so the third analysis follows certify_quarter_step and not certify_half_step.
  const std::string two = run("two", "/configs/experiments/search_ga-staged_paper.yaml", "/configs/genomes/paper_walker.json", false);
  ReportOptions options;
  options.render = false;
  BuildReport({walker, grid, two}, (dir / "report").string(), options);
  const std::string html = ReadText(dir / "report" / "index.html");
  const std::size_t first = html.find("yes, at all three time steps (0.001 s, 0.0005 s and 0.00025 s)");
  EXPECT_NE(first, std::string::npos) << html.substr(html.find("certified"), 300);
  EXPECT_EQ(html.find("yes, at all three time steps", first + 1), std::string::npos) << "one run of three steps certifies";
  const std::size_t second = html.find("at 0.001 s and 0.0005 s only: at 0.00025 s, walk");
  ASSERT_NE(second, std::string::npos) << html.substr(html.rfind("certified"), 300);
  EXPECT_GT(second, first) << "paper_walker.json (the first run) is the one certified at three steps";
  const std::size_t third = html.find("yes, at both time steps (0.001 s and 0.0005 s)");
  ASSERT_NE(third, std::string::npos) << "a run asking two steps is judged at two";
  EXPECT_GT(third, second) << "and it is the third run";
  EXPECT_EQ(html.find("yes, at both time steps", third + 1), std::string::npos) << "a run asking three steps is not judged at two";
  // The caption names the quarter step for the runs analysed there: the first and second, not the third.
  const std::string caption = "(with --quarter-step, as this run's certificate asks)";
  EXPECT_LT(html.find(caption), first);
  const std::size_t last_caption = html.rfind(caption);
  EXPECT_TRUE(last_caption > first && last_caption < second) << "the third run's gait names no quarter step";
}

TEST(ChampionGait, EnergyAndSpringSamplesAreTheLifesOwn) {
  const SyntheticChampion ref = ReferenceWalker();
  LifeRecorder life(1);
  const Evaluation e = Evaluate(ref.genome, ref.config, &life);
  ASSERT_FALSE(life.energy.empty());
  // The first sample is the launch state, whose total the evaluation records; a dropped or doubled
  // term (the launch has kinetic, potential and contact-spring energy) moves it.
  const auto total = [](const AnalysisFigureData::Energy& s) { return s.kinetic + s.potential + s.elastic; };
  EXPECT_NEAR(total(life.energy.front()), e.energy.initial, 1e-9 * std::abs(e.energy.initial));
  double highest = -INFINITY;
  for (const auto& s : life.energy) highest = std::max(highest, total(s));
  EXPECT_LE(highest, e.energy.initial + e.energy.max_rise + 1e-9) << "a passive body gains no energy";
  EXPECT_LT(total(life.energy.back()), e.energy.initial - 1.0) << "30 s of walking spends the drop in the dampers";
  // Compression is positive shorter, of both legs: the largest is the gait descriptor's.
  double most = 0;
  for (const auto& s : life.springs) most = std::max({most, s.left, s.right});
  EXPECT_GT(most, 0);
  EXPECT_NEAR(most, e.gait.leg_compression_max, 1e-12);
  // Contacts of each foot are disjoint intervals in time order, over the whole life.
  ASSERT_FALSE(life.contacts.empty());
  double end[2] = {-1, -1};
  for (const auto& c : life.contacts) {
    EXPECT_LT(c.start, c.end);
    EXPECT_GE(c.start, end[c.foot]);
    end[c.foot] = c.end;
  }
  EXPECT_GT(std::min(end[0], end[1]), 0.9 * e.lifetime) << "both feet keep stepping to the end";
  // Each column is its own leg: in single support the leg that carries the body is the shorter one.
  const auto touching = [&](int foot, double t) {
    return std::any_of(life.contacts.begin(), life.contacts.end(),
                       [&](const auto& c) { return c.foot == foot && c.start <= t && t < c.end; });
  };
  int single = 0, stance_shorter = 0;
  for (const auto& s : life.springs) {
    const bool left = touching(0, s.time), right = touching(1, s.time);
    if (left == right) continue;
    ++single;
    stance_shorter += left ? s.left > s.right : s.right > s.left;
  }
  ASSERT_GT(single, 1000);
  EXPECT_GT(stance_shorter, 0.9 * single);
}

TEST(ChampionGait, ReportShowsClassCertificateAndEveryFigureThenTheSweepItFinds) {
  const fs::path run = ReferenceRun("gait_report");
  const fs::path out = run.parent_path() / "report";
  ReportOptions options;
  options.render = false;
  BuildReport({run.string()}, out.string(), options);
  const fs::path gait = out / "walker_run" / "gait";
  for (const char* stem : {"phase_portrait", "return_map", "multipliers", "gait_diagram", "energy", "leg_springs"}) {
    for (const char* ext : {".png", ".svg", ".gp", ".csv"}) {
      const fs::path p = gait / (std::string(stem) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 30u) << p;
    }
  }
  EXPECT_FALSE(fs::exists(gait / "bifurcation.png"));
  const Csv multipliers = ReadCsv(gait / "multipliers.csv");
  ASSERT_FALSE(multipliers.rows.empty());
  EXPECT_NEAR(multipliers.At(0, "abs"), 0.8227, 5e-4);
  const Csv energy = ReadCsv(gait / "energy.csv");
  EXPECT_NEAR(energy.At(0, "total"), energy.At(0, "kinetic") + energy.At(0, "potential") + energy.At(0, "elastic"), 1e-8);
  std::string html = ReadText(out / "index.html");
  for (const char* s : {"The champion's gait", "<td class=\"num\">walk</td>", "period 1", "0.8227",
                        "<td class=\"num\">yes, at both time steps (0.001 s and 0.0005 s)</td>", "walker_run/gait/energy.png", "walker_run/gait/leg_springs.svg",
                        "walker_run/gait/phase_portrait.csv", "No bifurcation diagram"}) {
    EXPECT_NE(html.find(s), std::string::npos) << s;
  }

  // A sweep left by `pdw analyze --out RUN/analysis --sweep ...`: the next report draws it.
  fs::create_directories(run / kRunAnalysisDir);
  const std::string sweep = SweepCsv();
  WriteText(run / kRunAnalysisDir / "bifurcation.csv", sweep);
  BuildReport({run.string()}, out.string(), options);
  EXPECT_EQ(ReadText(gait / "bifurcation.csv"), sweep);
  EXPECT_GT(fs::file_size(gait / "bifurcation.png"), 30u);
  EXPECT_GT(fs::file_size(gait / "bifurcation.svg"), 30u);
  html = ReadText(out / "index.html");
  EXPECT_NE(html.find("walker_run/gait/bifurcation.png"), std::string::npos);
  EXPECT_EQ(html.find("No bifurcation diagram"), std::string::npos);

  // A sweep that found no gait at any slope (pdw analyze's own output, nothing to draw): the page
  // says so rather than that no sweep was run.
  {
    Continuation none;
    for (int i = 0; i < 3; ++i) {
      ContinuationPoint p;
      p.parameter = (4.0 + i) * M_PI / 180.0;
      p.fixed_point.period = 1;  // as pdw analyze leaves an orbit it did not find: the period asked
      p.fell = true;
      none.points.push_back(p);
    }
    WriteText(run / kRunAnalysisDir / "bifurcation.csv", BifurcationCsv(none));
  }
  BuildReport({run.string()}, out.string(), options);
  EXPECT_FALSE(fs::exists(gait / "bifurcation.png"));
  html = ReadText(out / "index.html");
  EXPECT_NE(html.find("found no periodic gait at any of its slopes"), std::string::npos);
  EXPECT_EQ(html.find("no slope sweep in this run directory"), std::string::npos);

  // The sweep removed: the next report into the same folder leaves no stale diagram behind.
  fs::remove_all(run / kRunAnalysisDir);
  BuildReport({run.string()}, out.string(), options);
  EXPECT_FALSE(fs::exists(gait / "bifurcation.png"));
  EXPECT_FALSE(fs::exists(gait / "bifurcation.csv"));
}

// A sweep whose attractor was recorded at every slope but whose branch never converged (a
// period-2 gait continued at period 1 left such a file), and one whose branch converged while
// every attractor fell: each is drawn with the series it has. Asked to draw both, gnuplot fails on
// the series without a point ("all points y2 value undefined!").
TEST(ChampionGait, ASweepWithOneSeriesIsDrawnWithThatSeriesAlone) {
  const fs::path run = ReferenceRun("one_series", 10);
  const fs::path out = run.parent_path() / "report";
  const fs::path gait = out / "walker_run" / "gait";
  ReportOptions options;
  options.render = false;
  fs::create_directories(run / kRunAnalysisDir);
  for (const bool branch : {false, true}) {
    Continuation c;
    for (int i = 0; i < 3; ++i) {
      ContinuationPoint p;
      p.parameter = (4.0 + i) * M_PI / 180.0;
      p.fixed_point.period = 1;
      if (branch) {
        p.fixed_point.converged = true;
        p.floquet.multipliers = {{0.5 + 0.2 * i, 0.0}};
        p.floquet.max_abs = 0.5 + 0.2 * i;
        p.floquet.stable = true;
        p.fell = true;
      } else {
        p.fixed_point.residual = std::numeric_limits<double>::infinity();
        p.attractor_period = 2;
        p.returns = {0.40 + 0.01 * i, 0.46, 0.40 + 0.01 * i, 0.46};
      }
      c.points.push_back(p);
    }
    fs::remove(run / kRunAnalysisDir / "bifurcation.csv");
    WriteText(run / kRunAnalysisDir / "bifurcation.csv", BifurcationCsv(c));
    BuildReport({run.string()}, out.string(), options);
    EXPECT_GT(fs::file_size(gait / "bifurcation.png"), 30u) << "branch " << branch;
    const std::string gp = ReadText(gait / "bifurcation.gp");
    EXPECT_EQ(gp.find("column('max_abs')") != std::string::npos, branch) << gp;
    EXPECT_EQ(gp.find("column('stride_variable')") != std::string::npos, !branch) << gp;
  }
}

TEST(ChampionGait, ASweepFileThatIsNotPdwAnalyzesStopsTheReportBeforeItWrites) {
  const fs::path run = FreshDir("bad_sweep") / "walker_run";
  WriteSyntheticRun(run.string(), {8, 3, 5, 25.0, true});
  fs::create_directories(run / kRunAnalysisDir);
  const fs::path out = run.parent_path() / "report";
  ReportOptions options;
  options.render = false;
  const std::string path = (run / kRunAnalysisDir / "bifurcation.csv").string();

  WriteText(path, "slope,angle\n0.1,0.4\n");
  try {
    BuildReport({run.string()}, out.string(), options);
    FAIL() << "a foreign header was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":1: header"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));

  std::string sweep = SweepCsv();
  sweep.insert(sweep.find('\n', sweep.find('\n') + 1) + 1, "0.1,1,1\n");  // a short third line
  WriteText(path, sweep);
  try {
    BuildReport({run.string()}, out.string(), options);
    FAIL() << "a short row was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3: row: 3 cells, expected 10"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
}  // namespace pdw::reports
