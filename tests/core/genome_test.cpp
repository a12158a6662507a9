#include "core/genome.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/input_error.hpp"

namespace pdw {
namespace {

const std::string kReference = std::string(PDW_SOURCE_DIR) + "/configs/genomes/reference.json";

/// The reference genome's own world (its search widened some gene ranges).
const Config& RefConfig() {
  static const Config c = LoadConfig(std::string(PDW_SOURCE_DIR) + "/configs/reference.yaml");
  return c;
}

std::string ErrorOf(const nlohmann::json& j) {
  try {
    GenomeFromJson(j, RefConfig(), "g.json");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

nlohmann::json ReferenceJson() {
  const Genome g = LoadGenome(kReference, RefConfig());
  nlohmann::json genes = GenesToJson(g);
  genes.erase("v_ini");
  genes.erase("omega_ini");
  genes.erase("slope");
  return {{"genes", genes}};
}

TEST(Genome, ReferenceLoadsAndOptionalGenesComeFromTheConfig) {
  Config c = RefConfig();
  c.genes[Index(Gene::slope)].fixed = 17.0;
  const Genome g = GenomeFromJson(ReferenceJson(), c, "g.json");
  EXPECT_DOUBLE_EQ(g[Gene::slope], 17.0);
  EXPECT_DOUBLE_EQ(g[Gene::v_ini], 0.0);
}

TEST(Genome, JsonRoundTripIsExact) {
  Genome g = GenomeFromJson(ReferenceJson(), RefConfig(), "g.json");
  g[Gene::k_leg] = 1234.5678901234567;
  const Genome back = GenomeFromJson(nlohmann::json::parse(nlohmann::json{{"genes", GenesToJson(g)}}.dump()),
                                     RefConfig(), "g.json");
  EXPECT_EQ(back, g);
  EXPECT_EQ(back.Hash(), g.Hash());
}

TEST(Genome, RejectsMissingGene) {
  nlohmann::json j = ReferenceJson();
  j["genes"].erase("k_leg");
  EXPECT_NE(ErrorOf(j).find("g.json: genes.k_leg: missing; every Table I gene is required"), std::string::npos);
}

TEST(Genome, RejectsUnknownGeneAndUnknownKey) {
  nlohmann::json j = ReferenceJson();
  j["genes"]["knee"] = 1.0;
  EXPECT_NE(ErrorOf(j).find("g.json: genes.knee: unknown gene; allowed: r_ini"), std::string::npos);
  nlohmann::json k = ReferenceJson();
  k["colour"] = "red";
  EXPECT_NE(ErrorOf(k).find("g.json: colour: unknown key; allowed: genes"), std::string::npos);
}

TEST(Genome, RejectsOutOfRangeAndNonNumericGenes) {
  nlohmann::json j = ReferenceJson();
  j["genes"]["m_h"] = 50.0;
  EXPECT_NE(ErrorOf(j).find("genes.m_h: 50.000000 is out of range [1, 10] kg"), std::string::npos) << ErrorOf(j);
  j["genes"]["m_h"] = "heavy";
  EXPECT_NE(ErrorOf(j).find("genes.m_h: must be a number (kg)"), std::string::npos);
}

TEST(Genome, RejectsMalformedFile) {
  EXPECT_NE(ErrorOf(nlohmann::json::array()).find("must be a JSON object"), std::string::npos);
  try {
    LoadGenome(std::string(PDW_SOURCE_DIR) + "/CMakeLists.txt", RefConfig());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("CMakeLists.txt:1: malformed JSON: syntax error"), std::string::npos) << e.what();
  }
}

std::string LoadError(const std::string& path) {
  try {
    LoadGenome(path, RefConfig());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Genome, FileWithADuplicateGeneIsRefused) {
  const std::string path = ::testing::TempDir() + "pdw_genome_duplicate.json";
  std::ofstream(path) << "{\"genes\": {\n  \"m_h\": 4.0,\n  \"m_h\": 5.0\n}}";
  EXPECT_EQ(LoadError(path), path + ":3: genes.m_h: duplicate key; each key may appear once in an object");
  std::filesystem::remove(path);
}

TEST(Genome, FileWithAHugeNumberADirectoryOrNoEndIsRefused) {
  const std::string path = ::testing::TempDir() + "pdw_genome_huge.json";
  std::ofstream(path) << "{\"genes\": {\"m_h\": 1e999}}";
  EXPECT_EQ(LoadError(path), path + ":1: a number is beyond the range of a double (about 1.8e308)");
  std::filesystem::remove(path);
  EXPECT_EQ(LoadError(std::string(PDW_SOURCE_DIR) + "/configs/genomes"),
            std::string(PDW_SOURCE_DIR) + "/configs/genomes: is a directory; expected a genome file");
  EXPECT_EQ(LoadError("/dev/zero"), "/dev/zero: larger than 16 MiB; a genome file is a small text file");
}

TEST(Genome, FixedGenesOverrideOnlyWhatTheConfigFixes) {
  Config c = RefConfig();
  c.genes[Index(Gene::m_h)].evolve = false;
  c.genes[Index(Gene::m_h)].fixed = 3.0;
  const Genome g = GenomeFromJson(ReferenceJson(), RefConfig(), "g.json");
  const Genome f = ApplyFixedGenes(g, c);
  EXPECT_DOUBLE_EQ(f[Gene::m_h], 3.0);
  EXPECT_DOUBLE_EQ(f[Gene::k_leg], g[Gene::k_leg]);
}

}  // namespace
}  // namespace pdw
