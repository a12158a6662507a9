// One road from genome to result: a config that fixes a gene gives one answer in every command.
// The reference walker's config with m_h fixed at 3 kg (the genome says 5.49 kg): what simulate
// prints, what evolution scores and what render draws must all be the 3 kg body.

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "core/config.hpp"
#include "core/genome.hpp"
#include "evo/evaluator.hpp"
#include "sim/evaluate.hpp"
#include "support/command.hpp"

namespace pdw {
namespace {

namespace fs = std::filesystem;

const std::string kSrc = PDW_SOURCE_DIR;

struct FixedGeneCase {
  fs::path dir, config, genome;
};

std::string ReadAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

FixedGeneCase MakeFixedGeneCase() {
  FixedGeneCase c;
  c.dir = fs::temp_directory_path() / ("pdw_fixed_genes_" + std::to_string(::getpid()));
  fs::create_directories(c.dir);
  c.config = c.dir / "fixed_m_h.yaml";
  std::ofstream(c.config) << ReadAll(kSrc + "/configs/reference.yaml") << "  m_h: {fixed: 3.0}\n";
  c.genome = kSrc + "/configs/genomes/reference.json";
  return c;
}

testing_support::CommandResult Pdw(const std::string& args) {
  return testing_support::RunCommand(std::string(PDW_BINARY) + " " + args);
}

TEST(FixedGenes, SimulateAndEvolutionScoreTheSameBody) {
  const FixedGeneCase c = MakeFixedGeneCase();
  const Config config = LoadConfig(c.config.string());
  const Genome genome = LoadGenome(c.genome.string(), config);
  ASSERT_NE(genome[Gene::m_h], 3.0) << "the genome must disagree with the config, or this proves nothing";

  const auto r = Pdw("simulate --config " + c.config.string() + " --genome " + c.genome.string() + " --json");
  ASSERT_EQ(r.code, 0) << r.out;
  const nlohmann::json simulated = nlohmann::json::parse(r.out);

  // What pdw evolve does with an individual: EvaluatePopulation.
  Population pop(1);
  pop[0].genome = genome;
  EvaluationCounts counts;
  std::atomic<bool> stop{false};
  ASSERT_TRUE(EvaluatePopulation(pop, {}, config, 1, stop, counts));
  EXPECT_EQ(simulated.dump(), ToJson(pop[0].result).dump());

  // And it is not the genome's own 5.49 kg body.
  Genome own = genome;
  Config unfixed = config;
  unfixed.genes[Index(Gene::m_h)].evolve = true;
  EXPECT_NE(simulated.dump(), ToJson(Evaluate(own, unfixed)).dump());
}

TEST(FixedGenes, RenderDrawsTheBodyThatWasScored) {
  const FixedGeneCase c = MakeFixedGeneCase();
  const std::string size = " --width 96 --height 64 --time 6 --title t";
  // The scored life, as simulate records it, drawn from its trajectory...
  const fs::path traj = c.dir / "scored.jsonl";
  ASSERT_EQ(Pdw("simulate --config " + c.config.string() + " --genome " + c.genome.string() + " --trajectory " +
                traj.string()).code, 0);
  const fs::path from_file = c.dir / "from_file.png", direct = c.dir / "direct.png", own = c.dir / "own.png";
  ASSERT_EQ(Pdw("render --trajectory " + traj.string() + " --out " + from_file.string() + size).code, 0);
  // ... and render simulating the genome itself under the same config: the same picture.
  const auto r = Pdw("render --config " + c.config.string() + " --genome " + c.genome.string() + " --out " +
                     direct.string() + size);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_EQ(ReadAll(direct), ReadAll(from_file));
  // The genome's own body (the reference config does not fix m_h) looks different by then.
  ASSERT_EQ(Pdw("render --config " + kSrc + "/configs/reference.yaml --genome " + c.genome.string() + " --out " +
                own.string() + size).code, 0);
  EXPECT_NE(ReadAll(own), ReadAll(direct));
}

}  // namespace
}  // namespace pdw
