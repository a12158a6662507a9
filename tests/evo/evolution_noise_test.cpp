// Whole runs under evaluation.noise (evo/evolution.hpp): the same files with 1 and 2 workers, and
// after an interruption or a kill -9 at any moment and a resume; the noise written to config.yaml
// (and, without noise, no evaluation section at all).

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "evo/evolution.hpp"
#include "support/process.hpp"
#include "support/run_files.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

using testing_support::ExpectSameRun;
using testing_support::ReadFile;

constexpr const char* kNoisyRun =
    "world: {slope_deg: 10}\n"
    "simulation: {max_time: 2}\n"
    "evolution: {population: 16, generations: 5, seed: 5}\n"
    "evaluation:\n"
    "  noise: {samples: 2, build_error: 0.02, push_impulse: 0.5, push_rate: 1, slope_sigma_deg: 0.2}\n";

Config Noisy() { return ParseConfig(kNoisyRun, "noisy.yaml"); }

fs::path FreshDir(const std::string& name) {
  return testing_support::FreshDir(testing_support::ScratchRoot("pdw_evo_noise_test"), name);
}

EvolveOutcome RunTo(const fs::path& dir, int workers, bool resume = false, int stop_after = -1) {
  std::atomic<bool> stop{false};
  return Evolve(Noisy(), {dir.string(), workers, resume}, stop, [&](const GenerationReport& r) {
    if (r.generation == stop_after) stop = true;
  });
}

/// The noisy run with one worker, made once for the tests that compare against it.
const fs::path& Whole() {
  static const fs::path d = [] {
    const fs::path out = FreshDir("whole");
    EXPECT_EQ(RunTo(out, 1).stop_reason, "generations");
    return out;
  }();
  return d;
}

TEST(EvolutionNoise, SameSeedSameFilesWithOneAndTwoWorkers) {
  const fs::path two = FreshDir("w2");
  RunTo(two, 2);
  ExpectSameRun(Whole(), two);
}

TEST(EvolutionNoise, EverySurvivorIsJudgedAgain) {
  std::stringstream gen(ReadFile(Whole() / "generations.csv"));
  std::string line;
  std::getline(gen, line);
  int rows = 0;
  while (std::getline(gen, line)) {
    // generation,evaluated,reused,...: all 16 evaluated in every generation, none reused.
    EXPECT_EQ(line.substr(line.find(',') + 1).rfind("16,0,", 0), 0u) << line;
    ++rows;
  }
  EXPECT_EQ(rows, 5);
}

TEST(EvolutionNoise, InterruptedAndResumedEqualsUninterrupted) {
  const fs::path split = FreshDir("split");
  EXPECT_TRUE(RunTo(split, 2, false, /*stop_after*/ 1).interrupted);
  EXPECT_EQ(RunTo(split, 1, true).stop_reason, "generations");
  ExpectSameRun(Whole(), split);
}

TEST(EvolutionNoise, KilledAtAnyMomentResumesToTheSameRun) {
  const fs::path killed = FreshDir("kill_9");
  fs::create_directories(killed.parent_path());
  const fs::path cfg = killed.parent_path() / "noisy.yaml";
  std::ofstream(cfg) << kNoisyRun;
  // NOTE: whenever the kill lands (or after the run ended, on a fast machine), the resumed run must
  // be the whole one: the assertion does not depend on the moment.
  testing_support::EvolveKilledAt(PDW_BINARY, cfg, killed, {40, 120, 200, 280});
  std::atomic<bool> stop{false};
  Evolve(Noisy(), {killed.string(), 1, /*resume*/ true}, stop);
  ExpectSameRun(Whole(), killed);
}

TEST(EvolutionNoise, ConfigYamlHoldsTheNoiseAndOnlyWhenItIsOn) {
  const std::string yaml = ReadFile(Whole() / "config.yaml");
  EXPECT_NE(yaml.find("evaluation:"), std::string::npos) << yaml;
  EXPECT_NE(yaml.find("samples: 2"), std::string::npos) << yaml;
  EXPECT_EQ(ParseConfig(yaml, "config.yaml"), Noisy());
  EXPECT_EQ(ToYaml(Config::Defaults()).find("\nevaluation:"), std::string::npos);
}

}  // namespace
}  // namespace pdw
