#include "core/config.hpp"

#include <gtest/gtest.h>

#include "core/input_error.hpp"

namespace pdw {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseConfig(yaml, "test.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Config, DefaultsAreThePapersTableTwo) {
  const Config c = ParseConfig("", "empty.yaml");
  EXPECT_EQ(c.evolution.population, 256);
  EXPECT_EQ(c.evolution.generations, 100);
  EXPECT_DOUBLE_EQ(c.evolution.crossover_rate, 0.7);
  EXPECT_DOUBLE_EQ(c.evolution.mutation_rate, 0.25);
  EXPECT_DOUBLE_EQ(c.evolution.mutation_amount, 0.10);
  EXPECT_TRUE(c.genes[Index(Gene::k_leg)].evolve);
  EXPECT_FALSE(c.genes[Index(Gene::slope)].evolve);
}

TEST(Config, SlopeGeneFollowsTheWorldUnlessEvolved) {
  const Config c = ParseConfig("world: {slope_deg: 12}\n", "t.yaml");
  EXPECT_DOUBLE_EQ(c.genes[Index(Gene::slope)].fixed, 12.0);
  const Config e = ParseConfig("genes: {slope: {evolve: true, min: 5, max: 25}}\n", "t.yaml");
  EXPECT_TRUE(e.genes[Index(Gene::slope)].evolve);
  EXPECT_DOUBLE_EQ(e.genes[Index(Gene::slope)].max, 25.0);
}

TEST(Config, FixedGeneStopsEvolvingAndWidensItsRange) {
  const Config c = ParseConfig("genes:\n  m_h: {fixed: 12.5}\n", "t.yaml");
  const GeneBounds& b = c.genes[Index(Gene::m_h)];
  EXPECT_FALSE(b.evolve);
  EXPECT_DOUBLE_EQ(b.fixed, 12.5);
  EXPECT_GE(b.max, 12.5);
}

TEST(Config, ResolvedYamlRoundTrips) {
  const Config a = ParseConfig("world: {slope_deg: 7.25, feet: false}\nevolution: {population: 32, seed: 99}\n"
                               "genes: {k_leg: {min: 1000, max: 3000}, m_h: {fixed: 4}}\n", "t.yaml");
  const Config b = ParseConfig(ToYaml(a), "resolved.yaml");
  EXPECT_EQ(ToYaml(a), ToYaml(b));
  EXPECT_DOUBLE_EQ(b.world.slope_deg, 7.25);
  EXPECT_FALSE(b.world.feet);
  EXPECT_EQ(b.evolution.seed, 99u);
  EXPECT_DOUBLE_EQ(b.genes[Index(Gene::k_leg)].min, 1000.0);
  EXPECT_FALSE(b.genes[Index(Gene::m_h)].evolve);
}

TEST(Config, RejectsUnknownKeyWithLineAndAllowedKeys) {
  const std::string e = ErrorOf("world:\n  slope_dg: 10\n");
  EXPECT_NE(e.find("test.yaml:2: world.slope_dg: unknown key; allowed:"), std::string::npos) << e;
  EXPECT_NE(e.find("slope_deg"), std::string::npos) << e;
}

TEST(Config, RejectsOutOfRangeValueNamingTheRange) {
  const std::string e = ErrorOf("world:\n  slope_deg: 60\n");
  EXPECT_NE(e.find("test.yaml:2: world.slope_deg: 60 is out of range [0, 45] degree"), std::string::npos) << e;
}

TEST(Config, RejectsNonNumbers) {
  const std::string e = ErrorOf("simulation: {max_time: long}\n");
  EXPECT_NE(e.find("simulation.max_time: 'long' is not a number"), std::string::npos) << e;
}

TEST(Config, RejectsMalformedYaml) {
  const std::string e = ErrorOf("world: {slope_deg: 10\n");
  EXPECT_NE(e.find("test.yaml:"), std::string::npos) << e;
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
}

TEST(Config, RejectsUnknownSectionAndUnknownGene) {
  EXPECT_NE(ErrorOf("wrld: {}\n").find("wrld: unknown key; allowed: world, simulation"), std::string::npos);
  const std::string e = ErrorOf("genes:\n  k_legs: {min: 1}\n");
  EXPECT_NE(e.find("test.yaml:2: genes.k_legs: unknown gene; allowed: r_ini"), std::string::npos) << e;
}

TEST(Config, RejectsGeneRangeThatIsInvertedOrUnphysical) {
  EXPECT_NE(ErrorOf("genes: {m_h: {min: 5, max: 2}}\n").find("genes.m_h: min 5"), std::string::npos);
  EXPECT_NE(ErrorOf("genes: {m_h: {min: -1}}\n").find("genes.m_h.min: -1 is out of range [0.001, 1000] kg"),
            std::string::npos);
  EXPECT_NE(ErrorOf("genes: {m_h: {colour: red}}\n").find("genes.m_h.colour: unknown key; allowed: min, max, evolve, fixed"),
            std::string::npos);
}

TEST(Config, RejectsUnknownChoiceAndNegativeSeed) {
  EXPECT_NE(ErrorOf("fitness: {function: jumping}\n").find("fitness.function: 'jumping' is not one of: walking, running"),
            std::string::npos);
  EXPECT_NE(ErrorOf("evolution: {seed: -4}\n").find("evolution.seed: '-4' is not a whole number"), std::string::npos);
}

TEST(Config, RejectsMissingFile) {
  try {
    LoadConfig("no/such/file.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no/such/file.yaml: cannot open"), std::string::npos);
  }
}

}  // namespace
}  // namespace pdw
