// MAP-Elites through pdw evolve (evo/map_elites_search.hpp): the same run files and archive.csv for
// 1 and 2 workers, a stopped and resumed run equal to one never stopped, lineage from the archive's
// elites, and a forged archive in the checkpoint refused.

#include "evo/map_elites_search.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "core/input_error.hpp"
#include "evo/archive_csv.hpp"
#include "evo/evolution.hpp"
#include "evo/run_format.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

// Two random batches, then four of iso+line children, on a coarse grid.
constexpr const char* kRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 1}\n"
    "evolution:\n"
    "  algorithm: map_elites\n"
    "  population: 8\n"
    "  generations: 6\n"
    "  seed: 5\n"
    "  map_elites: {x_bins: 5, y_bins: 5, initial_batches: 2}\n";

fs::path Root() { return testing_support::ScratchRoot("pdw_search_map_elites_test"); }
fs::path FreshDir(const std::string& name) { return testing_support::FreshDir(Root(), name); }
std::string Read(const fs::path& p) { return testing_support::ReadFile(p); }

Config RunConfig() {
  fs::create_directories(Root());
  const fs::path f = Root() / "map_elites.yaml";
  std::ofstream(f) << kRun;
  return LoadConfig(f.string());
}

void ExpectSameRun(const fs::path& a, const fs::path& b) {
  testing_support::ExpectSameRunAndCheckpoint(a, b);
  EXPECT_EQ(Read(a / "archive.csv"), Read(b / "archive.csv"));
}

EvolveOutcome RunTo(const fs::path& dir, int workers, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  return Evolve(RunConfig(), {dir.string(), workers, resume}, stop, [&](const GenerationReport& r) {
    if (r.generation == stop_after) stop = true;
  });
}

const fs::path& Whole() {
  static const fs::path d = [] {
    const fs::path out = FreshDir("whole");
    RunTo(out, 1);
    return out;
  }();
  return d;
}

TEST(SearchMapElites, SameFilesForOneAndTwoWorkers) {
  const fs::path two = FreshDir("two");
  const EvolveOutcome o = RunTo(two, 2);
  EXPECT_EQ(o.stop_reason, "generations");
  ExpectSameRun(Whole(), two);
  // archive.csv is the checkpoint's archive: one row per elite, and it is not empty.
  const std::string csv = Read(two / "archive.csv");
  const auto rows = std::count(csv.begin(), csv.end(), '\n') - 1;
  const auto elites = nlohmann::json::parse(Read(two / "checkpoint.json"))["state"]["algorithm_state"]["map_elites"]["elites"].size();
  EXPECT_GT(rows, 0);
  EXPECT_EQ(static_cast<std::size_t>(rows), elites);
}

// generations.csv's archive columns are the archive's figures batch by batch: the last row's
// filled cells are archive.csv's rows, coverage is filled / 25 cells, and the QD score never falls.
TEST(SearchMapElites, GenerationsCsvHoldsCoverageAndQdScore) {
  const auto& cols = GenerationColumns();
  const std::size_t c_filled = ColumnIndex(cols, "filled_cells"), c_cov = ColumnIndex(cols, "coverage"),
                    c_qd = ColumnIndex(cols, "qd_score");
  std::vector<std::vector<double>> rows;
  ReadRunCsv((Whole() / "generations.csv").string(), cols, [&](const CsvRecord& r) { rows.push_back(r.values); });
  ASSERT_EQ(rows.size(), 6u);
  double last_qd = 0;
  for (const auto& r : rows) {
    EXPECT_GT(r[c_filled], 0);
    EXPECT_EQ(r[c_cov], r[c_filled] / 25.0);
    EXPECT_GE(r[c_qd], last_qd);
    last_qd = r[c_qd];
  }
  const std::string csv = Read(Whole() / "archive.csv");
  EXPECT_EQ(rows.back()[c_filled], static_cast<double>(std::count(csv.begin(), csv.end(), '\n') - 1));
}

TEST(SearchMapElites, AStoppedAndResumedRunIsTheRunNeverStopped) {
  const fs::path d = FreshDir("resumed");
  EXPECT_TRUE(RunTo(d, 1, false, 3).interrupted);
  EXPECT_EQ(RunTo(d, 2, true).stop_reason, "generations");
  ExpectSameRun(Whole(), d);
}

TEST(SearchMapElites, ChildrenDescendFromElitesOfTheArchive) {
  // After the random batches every body is an iso+line child of two earlier bodies.
  const auto& cols = IndividualColumns();
  const std::size_t c_gen = ColumnIndex(cols, "generation"), c_id = ColumnIndex(cols, "id"),
                    c_p1 = ColumnIndex(cols, "parent1"), c_p2 = ColumnIndex(cols, "parent2"),
                    c_origin = ColumnIndex(cols, "origin");
  int children = 0;
  ReadRunCsv((Whole() / "individuals.csv").string(), cols, [&](const CsvRecord& r) {
    const std::string origin(OriginNames()[std::size_t(r.values[c_origin])]);
    if (r.values[c_gen] < 2) {
      EXPECT_EQ(origin, "initial");
      return;
    }
    ++children;
    EXPECT_EQ(origin, "offspring");
    EXPECT_LT(r.values[c_p1], r.values[c_id]);
    EXPECT_LT(r.values[c_p2], r.values[c_id]);
    EXPECT_GE(r.values[c_p1], 0);
  });
  EXPECT_EQ(children, 4 * 8);
}

TEST(SearchMapElites, AForgedArchiveInTheCheckpointIsRefused) {
  const fs::path d = FreshDir("forged");
  RunTo(d, 1, false, 2);
  nlohmann::json cp = nlohmann::json::parse(Read(d / "checkpoint.json"));
  auto& elites = cp["state"]["algorithm_state"]["map_elites"]["elites"];
  ASSERT_FALSE(elites.empty());
  elites[0]["individual"]["result"]["fitness"] = 1e9;  // a fitness its result does not score
  std::ofstream(d / "checkpoint.json") << cp.dump();
  // The checksum catches the edit first; either way the run is refused before a byte changes.
  const std::string before = Read(d / "individuals.csv");
  EXPECT_THROW(RunTo(d, 1, true), InputError);
  EXPECT_EQ(Read(d / "individuals.csv"), before);
}

}  // namespace
}  // namespace pdw
