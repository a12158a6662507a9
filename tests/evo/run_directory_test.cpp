// The run directory: a checkpoint is evidence, not trust (every forged field refused, the files
// untouched), only pdw's own directories are written into, one pdw at a time, and what pdw writes
// pdw reads back.

#include "evo/run_directory.hpp"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <climits>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/input_error.hpp"
#include "evo/algorithm_state.hpp"
#include "evo/evolution.hpp"
#include "support/command.hpp"
#include "support/process.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;
using nlohmann::json;

namespace pdw {
namespace {

using testing_support::ForgeCheckpoint;

constexpr const char* kRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 1}\n"
    "evolution: {population: 8, generations: 4, seed: 5}\n";

fs::path Root() { return testing_support::ScratchRoot("pdw_run_directory_test"); }

fs::path FreshDir(const std::string& name) { return testing_support::FreshDir(Root(), name); }

std::string Read(const fs::path& p) { return testing_support::ReadFile(p); }

void Write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

/// The config file of the runs here, written once.
const fs::path& ConfigFile() {
  static const fs::path p = [] {
    fs::create_directories(Root() / "configs");
    const fs::path f = Root() / "configs" / "run.yaml";
    Write(f, kRun);
    return f;
  }();
  return p;
}

Config RunConfig(const std::string& yaml = kRun) { return ParseConfig(yaml, ConfigFile().string()); }

/// Every file of a directory and its bytes.
std::map<std::string, std::string> Snapshot(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = Read(e.path());
  return files;
}

/// A run stopped after generation `last` (resumable).
fs::path RunStoppedAfter(const std::string& name, int last, const Config& config = RunConfig()) {
  const fs::path d = FreshDir(name);
  std::atomic<bool> stop{false};
  const EvolveOutcome r = Evolve(config, {d.string(), 2, false}, stop, [&](const GenerationReport& g) {
    if (g.generation == last) stop = true;
  });
  EXPECT_TRUE(r.interrupted || r.stop_reason == "generations");
  return d;
}

/// Resuming `dir` is refused with a message holding `what`, and leaves every file as it was.
void ExpectRefused(const fs::path& dir, const std::string& what, const Config& config = RunConfig()) {
  const auto before = Snapshot(dir);
  std::atomic<bool> stop{false};
  try {
    Evolve(config, {dir.string(), 1, true}, stop);
    ADD_FAILURE() << "accepted; expected: " << what;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
  }
  EXPECT_EQ(Snapshot(dir), before) << what;
}

// ---- the checkpoint's layout

TEST(RunDirectory, CheckpointLayoutIsPinned) {
  const fs::path d = RunStoppedAfter("layout", 0);
  const json j = json::parse(Read(d / "checkpoint.json"));
  std::string top, state;
  for (const auto& [k, v] : j.items()) top += k + ",";
  for (const auto& [k, v] : j.at("state").items()) state += k + ",";
  EXPECT_EQ(top, "checksum,format,state,version,");
  EXPECT_EQ(j.at("format"), "pdw-checkpoint");
  EXPECT_EQ(j.at("version"), 2);
  EXPECT_EQ(state,
            "algorithm,algorithm_state,algorithm_version,champion,champion_generation,finished,generation,"
            "generations_bytes,individuals_bytes,next_id,run,stop_reason,");
  EXPECT_EQ(j.at("state").at("algorithm"), "ga");
  EXPECT_EQ(j.at("state").at("algorithm_state").at("population").size(), 8u);
  EXPECT_EQ(j.at("state").at("run").at("seed"), 5);
  EXPECT_EQ(j.at("state").at("run").at("config_hash"), ConfigHash(RunConfig()));
  EXPECT_TRUE(fs::exists(d / ".pdw-run"));
  EXPECT_EQ(Read(d / ".pdw-run"), "pid " + std::to_string(::getpid()) + "\n");
}

TEST(RunDirectory, ResumeReadsBackTheStateItWrote) {
  const fs::path d = FreshDir("readback");
  std::atomic<bool> stop{false};
  const EvolveOutcome first = Evolve(RunConfig(), {d.string(), 2, false}, stop, [&](const GenerationReport& g) {
    if (g.generation == 1) stop = true;
  });
  ASSERT_TRUE(first.interrupted);
  const RunState& w = first.state;
  RunState r;
  {
    const RunDirectory run = RunDirectory::Resume(d.string(), RunConfig(), r);
  }
  EXPECT_EQ(r.generation, 1);
  EXPECT_EQ(r.next_id, w.next_id);
  EXPECT_EQ(r.algorithm, "ga");
  EXPECT_EQ(r.finished, false);
  EXPECT_EQ(r.champion_generation, w.champion_generation);
  ASSERT_TRUE(r.champion);
  EXPECT_EQ(IndividualToJson(*r.champion), IndividualToJson(*w.champion));
  ASSERT_EQ(r.population.size(), w.population.size());
  for (std::size_t i = 0; i < r.population.size(); ++i) {
    EXPECT_EQ(IndividualToJson(r.population[i]), IndividualToJson(w.population[i])) << i;
    EXPECT_EQ(r.population[i].genome, w.population[i].genome);
    EXPECT_EQ(r.population[i].result.fitness, w.population[i].result.fitness);
  }
}

TEST(RunDirectory, NonFiniteMetricsSurviveTheCheckpoint) {
  const Config c = RunConfig();
  Individual ind;
  ind.id = 3;
  for (std::size_t g = 0; g < kGeneCount; ++g) {
    ind.genome.values[g] = c.genes[g].evolve ? 0.5 * (c.genes[g].min + c.genes[g].max) : c.genes[g].fixed;
  }
  ind.result.distance = std::numeric_limits<double>::quiet_NaN();
  ind.result.froude = std::numeric_limits<double>::infinity();
  ind.result.energy.final = -std::numeric_limits<double>::infinity();
  ind.result.death = DeathReason::kNonFinite;
  const json j = json::parse(IndividualToJson(ind).dump());  // through text, as on disk
  const Individual back = IndividualFromJson(j, c, 8, "cp", "x");
  EXPECT_TRUE(std::isnan(back.result.distance));
  EXPECT_EQ(back.result.froude, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.result.energy.final, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(back.result.death, DeathReason::kNonFinite);
  EXPECT_EQ(back.genome, ind.genome);
}

// ---- forged checkpoints: refused with the files untouched

TEST(RunDirectory, RefusesAForgedPopulation) {
  const fs::path d = RunStoppedAfter("forged_pop", 1);
  const std::string cp = Read(d / "checkpoint.json");
  for (std::size_t n : {0u, 3u, 4u}) {
    Write(d / "checkpoint.json", cp);
    ForgeCheckpoint(d, [n](json& s) { s["algorithm_state"]["population"].get_ref<json::array_t&>().resize(n); });
    ExpectRefused(d, "state.algorithm_state.population: " + std::to_string(n) + " individuals; the run's population is 8");
  }
}

TEST(RunDirectory, RefusesAForgedGenerationAndIds) {
  const fs::path d = RunStoppedAfter("forged_gen", 1);
  const std::string cp = Read(d / "checkpoint.json");
  ForgeCheckpoint(d, [](json& s) { s["generation"] = INT_MAX; });
  ExpectRefused(d, "state.generation: must be a whole number in [0, 3]");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["next_id"] = 17; });
  ExpectRefused(d, "state.next_id: 17 is not (generation + 1) x population = 16");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { std::swap(s["algorithm_state"]["population"][0], s["algorithm_state"]["population"][1]); });
  ExpectRefused(d, "state.algorithm_state.population[0].id: 9 is not this generation's id 8");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["champion"]["id"] = 15; s["champion_generation"] = 0; });
  ExpectRefused(d, "state.champion.id: is not an id of generation 0");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["finished"] = true; s["stop_reason"] = "generations"; });
  ExpectRefused(d, "state.stop_reason: 'generations' does not fit generation 1 of 4");
}

// A run with a budget of 20 bodies (8 a generation), stopped after generation 1 (16 ids): its
// budget is not spent, so a checkpoint that says the budget stopped it is forged.
TEST(RunDirectory, RefusesAStopForABudgetNotSpent) {
  const Config budget = RunConfig(
      "world: {slope_deg: 10}\nsimulation: {max_time: 1}\n"
      "evolution: {population: 8, generations: 4, seed: 5, max_evaluations: 20}\n");
  const fs::path d = RunStoppedAfter("forged_budget", 1, budget);
  ForgeCheckpoint(d, [](json& s) { s["finished"] = true; s["stop_reason"] = "max_evaluations"; });
  ExpectRefused(d, "state.stop_reason: 'max_evaluations' does not fit generation 1 of 4", budget);
}

TEST(RunDirectory, RefusesForgedCsvSizes) {
  const fs::path d = RunStoppedAfter("forged_sizes", 1);
  const std::string cp = Read(d / "checkpoint.json");
  ForgeCheckpoint(d, [](json& s) { s["individuals_bytes"] = 0; s["generations_bytes"] = 0; });
  ExpectRefused(d, "state.individuals_bytes: must be a whole number in [1, ");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["individuals_bytes"] = s["individuals_bytes"].get<std::int64_t>() - 5; });
  ExpectRefused(d, "individuals.csv:17: the checkpoint's size of this file ends inside this line");
  Write(d / "checkpoint.json", cp);
  // A size at a row's end, but a generation short.
  const std::string csv = Read(d / "individuals.csv");
  const std::size_t cut = csv.rfind('\n', csv.size() - 2) + 1;
  ForgeCheckpoint(d, [cut](json& s) { s["individuals_bytes"] = cut; });
  ExpectRefused(d, "individuals.csv: 15 rows within the checkpoint's size; generations 0..1 have 16");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["generations_bytes"] = s["generations_bytes"].get<std::int64_t>() + 1000; });
  ExpectRefused(d, "a CSV is shorter than its checkpoint says");
}

TEST(RunDirectory, RefusesAForeignFormatVersionOrAlgorithm) {
  const fs::path d = RunStoppedAfter("forged_format", 0);
  const std::string cp = Read(d / "checkpoint.json");
  json j = json::parse(cp);
  j["format"] = "other-checkpoint";
  Write(d / "checkpoint.json", j.dump());
  ExpectRefused(d, "checkpoint.json: format: not a pdw checkpoint");
  j = json::parse(cp);
  j["version"] = 1;
  Write(d / "checkpoint.json", j.dump());
  // An older pdw's checkpoint: the message says what to do (tests/hostile/cases/hardening_old_inputs.cases).
  ExpectRefused(d, "checkpoint.json: version: 1 is an older pdw's checkpoint, which this pdw cannot resume (it reads "
                   "version 2 and has no converter): start the run again with pdw evolve and another --out");
  j["version"] = "2";
  Write(d / "checkpoint.json", j.dump());
  ExpectRefused(d, "checkpoint.json: version: \"2\": this pdw resumes checkpoints of version 2");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["algorithm"] = "pso"; });
  ExpectRefused(d, "state.algorithm: 'pso' is not an algorithm this pdw knows");
  Write(d / "checkpoint.json", cp);
  // An algorithm pdw knows, but not the run's.
  ForgeCheckpoint(d, [](json& s) { s["algorithm"] = "cmaes"; });
  ExpectRefused(d, "state.algorithm: 'cmaes' is not the config's evolution.algorithm ga");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["algorithm_version"] = 7; });
  ExpectRefused(d, "state.algorithm_version: this pdw reads version 1 of the ga's state");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["extra"] = 1; });
  ExpectRefused(d, "state.extra: unknown key");
  Write(d / "checkpoint.json", cp.substr(0, cp.size() / 2));
  ExpectRefused(d, "damaged checkpoint (not JSON)");
  Write(d / "checkpoint.json", "[1, 2]");
  ExpectRefused(d, "damaged checkpoint (not a JSON object)");
}

TEST(RunDirectory, RefusesForgedIndividuals) {
  const fs::path d = RunStoppedAfter("forged_ind", 1);
  const std::string cp = Read(d / "checkpoint.json");
  ForgeCheckpoint(d, [](json& s) { s["algorithm_state"]["population"][2]["genes"][3] = 100.0; });
  ExpectRefused(d, "state.algorithm_state.population[2].genes[3]: m_h must be a number in the run's range [1, 10] kg");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["champion"]["origin"] = "cloned"; });
  ExpectRefused(d, "state.champion.origin: must be one of: initial, survivor, offspring");
  Write(d / "checkpoint.json", cp);
  ForgeCheckpoint(d, [](json& s) { s["champion"]["result"].erase("steps"); });
  ExpectRefused(d, "state.champion.result: is not a result as pdw writes it");
  Write(d / "checkpoint.json", cp);
  // A result that the CSV does not hold: the checkpoint is not this run's.
  ForgeCheckpoint(d, [](json& s) { s["algorithm_state"]["population"][5]["result"]["fitness"] = 1234.5; });
  ExpectRefused(d, "individuals.csv:15: fitness: is not the checkpoint's; the checkpoint belongs to another run");
}

TEST(RunDirectory, RefusesACheckpointOfAnotherRun) {
  const fs::path a = RunStoppedAfter("other_a", 1);
  // Another seed: another config hash, so another run.
  Config seed6 = RunConfig();
  seed6.evolution.seed = 6;
  const fs::path b2 = RunStoppedAfter("other_b2", 2, seed6);
  fs::copy_file(b2 / "checkpoint.json", a / "checkpoint.json", fs::copy_options::overwrite_existing);
  ExpectRefused(a, "config.yaml: changed since the run began (its hash is not the checkpoint's), or the checkpoint is another run's");
  // The same config and seed, a later checkpoint: its sizes do not fit the files.
  const fs::path c = RunStoppedAfter("other_c", 2);
  fs::copy_file(c / "checkpoint.json", a / "checkpoint.json", fs::copy_options::overwrite_existing);
  ExpectRefused(a, "a CSV is shorter than its checkpoint says");
}

TEST(RunDirectory, RefusesAConfigEditedAfterTheRunBegan) {
  const fs::path d = RunStoppedAfter("edited", 1);
  // The run's own config.yaml edited: refused even with the original config given.
  Write(d / "config.yaml", Read(d / "config.yaml") + "# edited\n");
  ExpectRefused(d, "config.yaml: changed since the run began");
  const fs::path e = RunStoppedAfter("other_config", 1);
  Config other = RunConfig();
  other.world.slope_deg = 12;
  ExpectRefused(e, "differs from the run's own config", other);
  ForgeCheckpoint(e, [](json& s) { s["run"]["seed"] = 99; });
  ExpectRefused(e, "state.run.seed: is not the run's seed 5");
}

TEST(RunDirectory, ForgedCheckpointExitsTwoOnOneLine) {
  const fs::path d = RunStoppedAfter("forged_cli", 1);
  ForgeCheckpoint(d, [](json& s) { s["generation"] = -1; });
  const auto before = Snapshot(d);
  const auto r = testing_support::RunCommand(std::string(PDW_BINARY) + " evolve --config " + ConfigFile().string() +
                                             " --out " + d.string() + " --resume --workers 1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("state.generation: must be a whole number in [0, 3]; the run was left untouched"), std::string::npos)
      << r.out;
  EXPECT_EQ(Snapshot(d), before);
}

// ---- whose directory, and one pdw at a time

TEST(RunDirectory, RefusesAnOutThatHoldsTheConfig) {
  const fs::path d = FreshDir("holds_config");
  fs::create_directories(d);
  Write(d / "config.yaml", kRun);
  const auto before = Snapshot(d);
  const auto r = testing_support::RunCommand(std::string(PDW_BINARY) + " evolve --config " + (d / "config.yaml").string() +
                                             " --out " + d.string() + " --workers 1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("config.yaml: --config: is inside --out"), std::string::npos) << r.out;
  EXPECT_EQ(Snapshot(d), before);
}

TEST(RunDirectory, RefusesANonEmptyDirectoryPdwDidNotStart) {
  const fs::path d = FreshDir("users_dir");
  fs::create_directories(d);
  Write(d / "notes.txt", "mine");
  Write(d / "individuals.csv", "my own table\n");
  const auto before = Snapshot(d);
  for (bool resume : {false, true}) {
    std::atomic<bool> stop{false};
    try {
      Evolve(RunConfig(), {d.string(), 1, resume}, stop);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("holds files but was not started by pdw evolve (no .pdw-run)"), std::string::npos)
          << e.what();
    }
    EXPECT_EQ(Snapshot(d), before);
  }
  const fs::path f = FreshDir("out_is_file");
  fs::create_directories(f.parent_path());
  Write(f, "x");
  std::atomic<bool> stop{false};
  EXPECT_THROW(Evolve(RunConfig(), {f.string(), 1, false}, stop), InputError);
  EXPECT_EQ(Read(f), "x");
}

TEST(RunDirectory, ASecondProcessIsRefusedNamingTheHolder) {
  const fs::path d = RunStoppedAfter("locked", 1);
  // Another process's lock, as `pdw evolve` holds it: flock on the mark, its pid written inside.
  const int fd = ::open((d / ".pdw-run").c_str(), O_RDWR);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::flock(fd, LOCK_EX | LOCK_NB), 0);
  ASSERT_EQ(::ftruncate(fd, 0), 0);
  ASSERT_EQ(::pwrite(fd, "pid 4242\n", 9, 0), 9);
  const auto before = Snapshot(d);
  const auto r = testing_support::RunCommand(std::string(PDW_BINARY) + " evolve --config " + ConfigFile().string() +
                                             " --out " + d.string() + " --resume --workers 1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("another pdw evolve is writing this run directory (pid 4242)"), std::string::npos) << r.out;
  // NOTE: not yet one line: pdw evolve prints its banner before the run directory is opened
  // (src/cli/evolve_command.cpp, another part's file).
  EXPECT_EQ(Snapshot(d), before);
  ::close(fd);  // released: the run resumes
  std::atomic<bool> stop{false};
  EXPECT_EQ(Evolve(RunConfig(), {d.string(), 2, true}, stop).stop_reason, "generations");
}

TEST(RunDirectory, TwoEvolvesOnOneDirectoryOnlyOneRuns) {
  const fs::path d = FreshDir("two_evolves");
  const fs::path cfg = ConfigFile().parent_path() / "long.yaml";
  Write(cfg, "simulation: {max_time: 2}\nevolution: {population: 8, generations: 400, seed: 1}\n");
  const pid_t first = testing_support::Spawn({PDW_BINARY, "evolve", "--config", cfg.string(), "--out", d.string(), "--workers", "1"});
  // Wait until the first has the directory (its pid is in the mark).
  const std::string mine = "pid " + std::to_string(first) + "\n";
  for (int i = 0; i < 200 && Read(d / ".pdw-run") != mine; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  EXPECT_EQ(Read(d / ".pdw-run"), mine);
  const auto r = testing_support::RunCommand(std::string(PDW_BINARY) + " evolve --config " + cfg.string() + " --out " +
                                             d.string() + " --resume --workers 1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("(pid " + std::to_string(first) + ")"), std::string::npos) << r.out;
  // Killed, the first's lock goes with it: the next run on the directory goes ahead.
  kill(first, SIGKILL);
  testing_support::WaitStatus(first);
  RunLock probe(::open((d / ".pdw-run").c_str(), O_RDWR));
  EXPECT_EQ(::flock(probe.fd(), LOCK_EX | LOCK_NB), 0);
}

TEST(RunDirectory, TemporariesOfAKilledRunAreCleanedUpAndNothingElse) {
  const fs::path d = RunStoppedAfter("temporaries", 1);
  for (const char* name : {"individuals.csv.tmp.12345", "checkpoint.json.tmp.1", "champion.json.tmp.999"}) Write(d / name, "x");
  for (const char* name : {"notes.tmp.1", "individuals.csv.tmp.abc", "checkpoint.json.tmp."}) Write(d / name, "mine");
  std::atomic<bool> stop{false};
  Evolve(RunConfig(), {d.string(), 2, true}, stop);
  EXPECT_FALSE(fs::exists(d / "individuals.csv.tmp.12345"));
  EXPECT_FALSE(fs::exists(d / "checkpoint.json.tmp.1"));
  EXPECT_FALSE(fs::exists(d / "champion.json.tmp.999"));
  for (const char* name : {"notes.tmp.1", "individuals.csv.tmp.abc", "checkpoint.json.tmp."}) EXPECT_EQ(Read(d / name), "mine");
}

// ---- what pdw writes, pdw reads

TEST(RunDirectory, ARunsOwnConfigAlwaysResumesIt) {
  // A fixed incline outside the slope gene's default range: reading the resolved YAML widens that
  // range, so the run keeps the form that reads back to itself.
  const std::string yaml = "world: {slope_deg: 2}\nsimulation: {max_time: 1}\nevolution: {population: 8, generations: 3, seed: 2}\n";
  const fs::path d = RunStoppedAfter("own_config", 0, RunConfig(yaml));
  const std::string on_file = Read(d / "config.yaml");
  EXPECT_EQ(ToYaml(ParseConfig(on_file, "config.yaml")), on_file);
  std::atomic<bool> stop{false};
  EXPECT_EQ(Evolve(ParseConfig(on_file, (d / "config.yaml").string()), {d.string(), 1, true}, stop, [&](const GenerationReport&) {
              stop = true;
            }).interrupted,
            true);
  std::atomic<bool> go_on{false};
  EXPECT_EQ(Evolve(RunConfig(yaml), {d.string(), 1, true}, go_on).stop_reason, "generations");
  // And pdw report reads it.
  const auto r = testing_support::RunCommand(std::string(PDW_BINARY) + " report " + d.string() + " --out " +
                                             (Root() / "own_config_report").string() + " --no-render");
  EXPECT_EQ(r.code, 0) << r.out;
}

}  // namespace
}  // namespace pdw
