// pdw report from a small run: every figure's data checked against the run's own files, the
// comparison figures, and rejected input down to the message.

#include "reports/report.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "core/input_error.hpp"
#include "evo/run_directory.hpp"
#include "report_test_support.hpp"
#include "reports/figure_data.hpp"
#include "reports/run_data.hpp"
#include "reports/synthetic_run.hpp"

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

constexpr int kPopulation = 8;
constexpr int kGenerations = 3;

/// A small run: a real `pdw evolve` run when this build has the command (population 8, 3 generations,
/// half a second per body), else a synthetic one with the same files. Made once per test program.
const fs::path& SmallRun() {
  static const fs::path dir = [] {
    const fs::path d = FreshDir("small_run");
    if (PdwHas("evolve")) {
      const fs::path config = FreshDir("small_config") / "small.yaml";
      WriteText(config, "simulation:\n  max_time: 0.5\nevolution:\n  population: " + std::to_string(kPopulation) +
                            "\n  generations: " + std::to_string(kGenerations) + "\n  seed: 3\n");
      const CommandResult r = Pdw("evolve --config " + config.string() + " --out " + d.string() + " --workers 2");
      EXPECT_EQ(r.code, 0) << r.out;
    } else {
      WriteSyntheticRun(d.string(), {kPopulation, kGenerations, 3, 25.0, true});
    }
    return d;
  }();
  return dir;
}

/// The report of SmallRun(), built once (without the renderer: the browser test covers the video).
const fs::path& SmallReport() {
  static const fs::path out = [] {
    const fs::path o = FreshDir("small_report");
    ReportOptions options;
    options.render = false;
    BuildReport({SmallRun().string()}, o.string(), options);
    return o;
  }();
  return out;
}

/// individuals.csv grouped by generation, the way a reader of the file would do it.
std::map<int, std::vector<std::size_t>> RowsByGeneration(const Csv& ind) {
  std::map<int, std::vector<std::size_t>> by;
  for (std::size_t i = 0; i < ind.rows.size(); ++i) by[static_cast<int>(ind.At(i, "generation"))].push_back(i);
  return by;
}

void ExpectNear(double a, double b, const std::string& what) {
  EXPECT_NEAR(a, b, 1e-8 * std::max(1.0, std::abs(b))) << what;
}

TEST(Report, StepsFigureHoldsMaxAndMeanOfEachGeneration) {
  const Csv ind = ReadCsv(SmallRun() / "individuals.csv");
  const Csv gens = ReadCsv(SmallRun() / "generations.csv");
  const Csv steps = ReadCsv(SmallReport() / "small_run" / "steps.csv");
  const auto by = RowsByGeneration(ind);
  ASSERT_EQ(steps.rows.size(), by.size());
  ASSERT_EQ(gens.rows.size(), by.size());
  std::size_t row = 0;
  for (const auto& [gen, rows] : by) {
    double max = 0, sum = 0;
    for (std::size_t i : rows) {
      max = std::max(max, ind.At(i, "steps"));
      sum += ind.At(i, "steps");
    }
    EXPECT_EQ(steps.At(row, "generation"), gen);
    EXPECT_EQ(steps.At(row, "steps_max"), max) << "generation " << gen;
    ExpectNear(steps.At(row, "steps_mean"), sum / rows.size(), "steps_mean, generation " + std::to_string(gen));
    EXPECT_EQ(steps.At(row, "steps_max"), gens.At(row, "steps_max")) << "generations.csv, generation " << gen;
    ExpectNear(steps.At(row, "steps_mean"), gens.At(row, "steps_mean"), "generations.csv steps_mean");
    ++row;
  }
}

TEST(Report, FitnessFigureHoldsMaxAndMeanOfEachGeneration) {
  const Csv ind = ReadCsv(SmallRun() / "individuals.csv");
  const Csv gens = ReadCsv(SmallRun() / "generations.csv");
  const Csv fit = ReadCsv(SmallReport() / "small_run" / "fitness.csv");
  const auto by = RowsByGeneration(ind);
  ASSERT_EQ(fit.rows.size(), by.size());
  std::size_t row = 0;
  for (const auto& [gen, rows] : by) {
    double max = -1e300, min = 1e300, sum = 0;
    for (std::size_t i : rows) {
      const double f = ind.At(i, "fitness");
      max = std::max(max, f);
      min = std::min(min, f);
      sum += f;
    }
    ExpectNear(fit.At(row, "fitness_max"), max, "fitness_max, generation " + std::to_string(gen));
    ExpectNear(fit.At(row, "fitness_min"), min, "fitness_min");
    ExpectNear(fit.At(row, "fitness_mean"), sum / rows.size(), "fitness_mean");
    // The run's own log agrees (to the digits it printed).
    EXPECT_NEAR(fit.At(row, "fitness_max"), gens.At(row, "fitness_max"), 1e-6 * std::max(1.0, std::abs(max)));
    EXPECT_NEAR(fit.At(row, "fitness_mean"), gens.At(row, "fitness_mean"), 1e-6 * std::max(1.0, std::abs(max)));
    ++row;
  }
}

TEST(Report, FitnessDensityCountsSumToThePopulationOfEachGeneration) {
  const Csv ind = ReadCsv(SmallRun() / "individuals.csv");
  const Csv dens = ReadCsv(SmallReport() / "small_run" / "fitness_density.csv");
  const Csv mean = ReadCsv(SmallReport() / "small_run" / "fitness_density_mean.csv");
  const auto by = RowsByGeneration(ind);
  double run_max = -1e300;
  for (std::size_t i = 0; i < ind.rows.size(); ++i) run_max = std::max(run_max, ind.At(i, "fitness"));

  std::map<int, int> counted;
  std::map<int, int> bins;
  for (std::size_t r = 0; r < dens.rows.size(); ++r) {
    const int gen = static_cast<int>(dens.At(r, "generation"));
    counted[gen] += static_cast<int>(dens.At(r, "count"));
    ++bins[gen];
    EXPECT_GE(dens.At(r, "fitness_percent_low"), 0.0);
    EXPECT_LE(dens.At(r, "fitness_percent_high"), 100.0 + 1e-9);
  }
  ASSERT_EQ(counted.size(), by.size());
  for (const auto& [gen, rows] : by) {
    EXPECT_EQ(counted[gen], static_cast<int>(rows.size())) << "generation " << gen;
    EXPECT_EQ(counted[gen], kPopulation) << "generation " << gen;
    EXPECT_EQ(bins[gen], 50) << "generation " << gen;
  }
  // The average marker is the generation mean in percent of the run's maximum.
  std::size_t row = 0;
  for (const auto& [gen, rows] : by) {
    double sum = 0;
    for (std::size_t i : rows) sum += ind.At(i, "fitness");
    const double expected = run_max > 0 ? std::clamp(100.0 * sum / rows.size() / run_max, 0.0, 100.0) : 0.0;
    ExpectNear(mean.At(row++, "fitness_mean_percent"), expected, "mean percent, generation " + std::to_string(gen));
  }
  // The best body of the run sits in the top bin.
  bool top_bin_used = false;
  for (std::size_t r = 0; r < dens.rows.size(); ++r) {
    if (dens.At(r, "fitness_percent_high") > 99.99 && dens.At(r, "count") > 0) top_bin_used = true;
  }
  EXPECT_TRUE(top_bin_used || run_max <= 0);
}

TEST(Report, DeathsFigureCountsEveryCauseOfEachGeneration) {
  const Csv ind = ReadCsv(SmallRun() / "individuals.csv");
  const Csv deaths = ReadCsv(SmallReport() / "small_run" / "deaths.csv");
  const auto by = RowsByGeneration(ind);
  ASSERT_EQ(deaths.rows.size(), by.size());
  std::size_t row = 0;
  for (const auto& [gen, rows] : by) {
    std::map<std::string, int> expected;
    for (std::size_t i : rows) ++expected[ind.rows[i][ind.Col("death_reason")]];
    int total = 0;
    for (std::string_view reason : kDeathReasons) {
      const std::string r(reason);
      EXPECT_EQ(deaths.At(row, r), expected[r]) << r << ", generation " << gen;
      total += static_cast<int>(deaths.At(row, r));
    }
    EXPECT_EQ(total, static_cast<int>(rows.size()));
    ++row;
  }
}

TEST(Report, WritesEachFigureAsPngSvgScriptAndData) {
  const fs::path run = SmallReport() / "small_run";
  for (const char* stem : {"fitness_density", "steps", "fitness", "deaths"}) {
    for (const char* ext : {".png", ".svg", ".gp", ".csv"}) {
      const fs::path p = run / (std::string(stem) + ext);
      ASSERT_TRUE(fs::exists(p)) << p;
      EXPECT_GT(fs::file_size(p), 30u) << p;
    }
    // The script reads its data by a relative name, so the folder can be moved and restyled.
    const std::string gp = ReadText(run / (std::string(stem) + ".gp"));
    EXPECT_NE(gp.find("'" + std::string(stem) + ".csv'"), std::string::npos) << stem;
    EXPECT_EQ(gp.find(SmallReport().string()), std::string::npos) << stem;
  }
  const std::string png = ReadText(run / "steps.png");
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_NE(ReadText(run / "steps.svg").find("<svg"), std::string::npos);
}

TEST(Report, PageLinksOnlyRelativeFilesAndShowsTheGenomeWithUnits) {
  const std::string html = ReadText(SmallReport() / "index.html");
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("src=\"/"), std::string::npos);
  EXPECT_EQ(html.find("href=\"/"), std::string::npos);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  for (const char* s : {"small_run/fitness_density.png", "small_run/steps.svg", "small_run/deaths.csv",
                        "small_run/fitness.gp", "<code>k_leg</code>", "N m^-1", "[500, 20000]",
                        "<code>slope</code>", "fixed at 25", "video not available"}) {
    EXPECT_NE(html.find(s), std::string::npos) << s;
  }
  const Csv genome = ReadCsv(SmallReport() / "small_run" / "champion_genome.csv");
  EXPECT_EQ(genome.rows.size(), kGeneCount);
  EXPECT_EQ(genome.rows[0][0], "r_ini");
  EXPECT_EQ(genome.rows[0][2], "degree");
}

TEST(Report, ComparesPopulationsSlopesAndFeetOnCommonAxes) {
  const fs::path root = FreshDir("comparison_runs");
  WriteSyntheticRun((root / "p16_g4").string(), {16, 4, 1, 25.0, true});
  WriteSyntheticRun((root / "p8_g8").string(), {8, 8, 2, 25.0, true});
  WriteSyntheticRun((root / "slope_10").string(), {8, 8, 3, 10.0, true});
  WriteSyntheticRun((root / "nofeet").string(), {8, 8, 4, 25.0, false});
  const fs::path out = FreshDir("comparison_report");
  ReportOptions options;
  options.render = false;
  options.gait = false;  // the champions' gait figures are tests/reports/champion_gait_test.cpp's
  const ReportResult r = BuildReport({(root / "p16_g4").string(), (root / "p8_g8").string(), (root / "slope_10").string(),
                                      (root / "nofeet").string()}, out.string(), options);
  EXPECT_EQ(r.run_folders.size(), 4u);
  EXPECT_EQ(r.figures, 4 * 4 + 5);
  for (const char* stem : {"compare_steps", "compare_fitness", "search", "slope_sweep", "feet"}) {
    EXPECT_TRUE(fs::exists(out / "comparison" / (std::string(stem) + ".png"))) << stem;
    EXPECT_TRUE(fs::exists(out / "comparison" / (std::string(stem) + ".svg"))) << stem;
  }
  // Both population sizes end at the same number of bodies tested: 16 x 4 = 8 x 8.
  const Csv a = ReadCsv(out / "comparison" / "bodies_p16_g4.csv");
  const Csv b = ReadCsv(out / "comparison" / "bodies_p8_g8.csv");
  EXPECT_EQ(a.At(a.rows.size() - 1, "bodies_tested"), 64);
  EXPECT_EQ(b.At(b.rows.size() - 1, "bodies_tested"), 64);
  EXPECT_EQ(b.At(0, "bodies_tested"), 8);
  const Csv sweep = ReadCsv(out / "comparison" / "slope_sweep.csv");
  ASSERT_EQ(sweep.rows.size(), 4u);
  EXPECT_EQ(sweep.rows[0][0], "slope_10");  // sorted by incline
  const Csv feet = ReadCsv(out / "comparison" / "feet.csv");
  EXPECT_EQ(feet.At(3, "feet"), 0);
  EXPECT_NE(ReadText(out / "index.html").find("id=\"comparison\""), std::string::npos);
}

// A CMA-ES generation holds lambda bodies, not the config's population: the report says what ran.
TEST(Report, BodiesPerGenerationAreThoseOfTheRunNotTheConfig) {
  RunData run;
  for (int g : {0, 0, 0, 1, 1, 1, 1, 1, 1, 2, 2, 2}) run.individuals.push_back(IndividualRow{g});
  const GenerationSize size = BodiesPerGeneration(run);
  EXPECT_EQ(size.fewest, 3);
  EXPECT_EQ(size.most, 6);
  EXPECT_EQ(ToText(size), "3 to 6");
  EXPECT_EQ(ToText(GenerationSize{8, 8}), "8");

  if (!PdwHas("evolve")) GTEST_SKIP() << "this build has no pdw evolve";
  const fs::path d = FreshDir("cmaes_run");
  const fs::path config = FreshDir("cmaes_config") / "cmaes.yaml";
  WriteText(config, "simulation:\n  max_time: 0.3\nevolution: {algorithm: cmaes, population: 40, generations: 2, "
                    "seed: 3, cmaes_population: 5}\n");
  const CommandResult r = Pdw("evolve --config " + config.string() + " --out " + d.string() + " --workers 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const fs::path out = FreshDir("cmaes_report");
  ReportOptions options;
  options.render = false;
  options.gait = false;
  BuildReport({d.string()}, out.string(), options);
  const std::string page = ReadText(out / "index.html");
  EXPECT_NE(page.find("<td>cmaes</td><td class=\"num\">5</td>"), std::string::npos) << page.substr(0, 3000);
  EXPECT_EQ(page.find("<td class=\"num\">40</td>"), std::string::npos);
}

TEST(Report, SameRunNameTwiceGetsTwoFolders) {
  const fs::path root = FreshDir("same_name");
  WriteSyntheticRun((root / "a" / "run").string(), {4, 2, 1, 25.0, true});
  WriteSyntheticRun((root / "b" / "run").string(), {4, 2, 2, 25.0, true});
  ReportOptions options;
  options.render = false;
  const ReportResult r = BuildReport({(root / "a" / "run").string(), (root / "b" / "run/").string()},
                                     (root / "out").string(), options);
  ASSERT_EQ(r.run_folders.size(), 2u);
  EXPECT_TRUE(fs::exists(root / "out" / "run" / "steps.png"));
  EXPECT_TRUE(fs::exists(root / "out" / "run-2" / "steps.png"));
}

TEST(Report, OneGenerationRunStillDrawsTheDensity) {
  const fs::path root = FreshDir("one_generation");
  WriteSyntheticRun((root / "g1").string(), {4, 1, 1, 25.0, true});
  ReportOptions options;
  options.render = false;
  BuildReport({(root / "g1").string()}, (root / "out").string(), options);
  EXPECT_GT(fs::file_size(root / "out" / "g1" / "fitness_density.png"), 100u);
}

// ---- Rejected input: the message names the file, the line and the column.

/// A synthetic run with one file replaced, and the InputError that loading it throws.
std::string LoadError(const std::string& name, const std::string& file, const std::string& text) {
  const fs::path d = FreshDir(name);
  WriteSyntheticRun(d.string(), {4, 2, 1, 25.0, true});
  if (text.empty()) {
    fs::remove(d / file);
  } else {
    WriteText(d / file, text);
  }
  try {
    LoadRun(d.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

/// Replaces one field (by column name) on line `line` (1-based) of a CSV file.
void ReplaceField(const fs::path& file, int line, const std::string& column, const std::string& value) {
  const Csv csv = ReadCsv(file);
  std::stringstream in(ReadText(file));
  std::string out, l;
  for (int n = 1; std::getline(in, l); ++n) {
    if (n == line) {
      std::vector<std::string> f;
      std::stringstream s(l);
      std::string x;
      while (std::getline(s, x, ',')) f.push_back(x);
      f.at(csv.Col(column)) = value;
      l.clear();
      for (std::size_t i = 0; i < f.size(); ++i) l += (i ? "," : "") + f[i];
    }
    out += l + "\n";
  }
  WriteText(file, out);
}

/// The InputError of loading a synthetic run whose individuals.csv has one field replaced.
std::string FieldError(const std::string& name, int line, const std::string& column, const std::string& value) {
  const fs::path d = FreshDir(name);
  WriteSyntheticRun(d.string(), {4, 2, 1, 25.0, true});
  ReplaceField(d / "individuals.csv", line, column, value);
  try {
    LoadRun(d.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(RunData, MissingFileIsNamed) {
  const std::string e = LoadError("missing_gens", "generations.csv", "");
  EXPECT_NE(e.find("generations.csv: cannot open the run file"), std::string::npos) << e;
}

TEST(RunData, UnknownCauseOfDeathNamesFileLineAndColumn) {
  const std::string e = FieldError("bad_death", 3, "death_reason", "melted");
  EXPECT_NE(e.find("individuals.csv:3: death_reason: 'melted' is not one of: timeout, hip_touched"), std::string::npos) << e;
}

TEST(RunData, NonNumericStepsNamesFileLineAndColumn) {
  const std::string e = FieldError("bad_steps", 4, "steps", "three");
  EXPECT_NE(e.find("individuals.csv:4: steps: 'three' is not a whole number"), std::string::npos) << e;
}

TEST(RunData, NonFiniteFitnessNamesFileLineAndColumn) {
  const std::string e = FieldError("nan_fitness", 2, "fitness", "nan");
  EXPECT_NE(e.find("individuals.csv:2: fitness: 'nan' is not a finite number"), std::string::npos) << e;
}

TEST(RunData, ReusedMustBeZeroOrOne) {
  const std::string e = FieldError("bad_reused", 5, "reused", "yes");
  EXPECT_NE(e.find("individuals.csv:5: reused: 'yes' is not a whole number"), std::string::npos) << e;
}

TEST(RunData, ShortRowNamesFileAndLine) {
  const std::string e = LoadError("short_row", "generations.csv",
                                  "generation,evaluated,reused,fitness_max,fitness_mean,fitness_median,fitness_min,"
                                  "steps_max,steps_mean,best_id,distinct_genomes,filled_cells,coverage,qd_score,"
                                  "wall_time\n0,4,0,1.5\n");
  EXPECT_NE(e.find("generations.csv:2: the row has 4 fields, the header 15"), std::string::npos) << e;
}

TEST(RunData, MissingColumnIsNamed) {
  const std::string e = LoadError("no_column", "generations.csv", "generation,evaluated\n0,4\n");
  EXPECT_NE(e.find("generations.csv:1: reused: the header is not pdw's: column 3 is '', expected 'reused'"), std::string::npos) << e;
}

TEST(RunData, MalformedChampionNamesLine) {
  const std::string e = LoadError("bad_json", "champion.json", "{\n  \"genes\": {\n    \"m_h\": ,\n");
  EXPECT_NE(e.find("champion.json:3: malformed JSON"), std::string::npos) << e;
}

TEST(RunData, ChampionWithoutResultIsNamed) {
  const fs::path d = FreshDir("no_result_src");
  WriteSyntheticRun(d.string(), {4, 2, 1, 25.0, true});
  nlohmann::json j = nlohmann::json::parse(ReadText(d / "champion.json"));
  j.erase("result");
  const std::string e = LoadError("no_result", "champion.json", j.dump(2));
  EXPECT_NE(e.find("champion.json:1: result: missing"), std::string::npos) << e;
}

TEST(RunData, EmptyIndividualsIsAnError) {
  const std::string e = LoadError("no_rows", "individuals.csv", IndividualsHeader());
  EXPECT_NE(e.find("individuals.csv: no individuals"), std::string::npos) << e;
}

TEST(ReportCommand, CorruptRunExitsTwoNamingFileAndLine) {
  const fs::path d = FreshDir("cli_corrupt");
  WriteSyntheticRun(d.string(), {4, 2, 1, 25.0, true});
  WriteText(d / "generations.csv", "generation,evaluated,reused,fitness_max,fitness_mean,fitness_median,fitness_min,"
                                   "steps_max,steps_mean,best_id,distinct_genomes,filled_cells,coverage,qd_score,"
                                   "wall_time\n0,4,0,oops,1,1,1,1,1,1,4,nan,nan,nan,0.1\n");
  const CommandResult r = Pdw("report " + d.string() + " --out " + (FreshDir("cli_corrupt_out") / "r").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("generations.csv:2: fitness_max: 'oops' is not a finite number"), std::string::npos) << r.out;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
}

TEST(ReportCommand, MissingRunDirectoryExitsTwo) {
  const CommandResult r = Pdw("report /nonexistent/run --out " + (FreshDir("cli_missing") / "r").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/run: not a run directory"), std::string::npos) << r.out;
}

TEST(ReportCommand, BuildsAReportAndSaysWhere) {
  const fs::path out = FreshDir("cli_ok") / "r";
  const CommandResult r = Pdw("report " + SmallRun().string() + " --out " + out.string() + " --no-render");
  EXPECT_EQ(r.code, 0) << r.out;
  // 4 run figures and the champion's gait figures (how many depends on what the champion does).
  EXPECT_NE(r.out.find("report: 1 run(s), "), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(out / "index.html"));
  EXPECT_NE(ReadText(out / "index.html").find("The champion's gait"), std::string::npos);
  const CommandResult n = Pdw("report " + SmallRun().string() + " --out " + out.string() + " --no-render --no-gait");
  EXPECT_EQ(n.code, 0) << n.out;
  EXPECT_NE(n.out.find("report: 1 run(s), 4 figures"), std::string::npos) << n.out;
  EXPECT_EQ(ReadText(out / "index.html").find("The champion's gait"), std::string::npos);
}

}  // namespace
}  // namespace pdw::reports
