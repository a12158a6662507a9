// evaluation.noise's lives (sim/evaluate.hpp, EvaluateNoisy) and the draws it shares with pdw
// analyze (sim/noise.hpp): zero-size noise is the nominal life bit for bit; each kind of noise
// changes the reference walker's life; a life is a pure function of (genome, config, sample); the
// build-error draw is the one analyze's build_errors makes.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/evaluate.hpp"
#include "sim/noise.hpp"
#include "sim/sim_fixtures.hpp"

namespace pdw {
namespace {

using testing_support::ReferenceConfig;
using testing_support::ReferenceGenome;

/// The reference walker's world, its life cut to 10 s (13 double steps) to keep the tests short.
Config Reference() {
  Config c = ReferenceConfig();
  c.simulation.max_time = 10.0;
  return c;
}

TEST(EvaluationNoise, ZeroSizeNoiseIsTheNominalLifeBitForBit) {
  Config c = Reference();
  c.evaluation.noise.samples = 3;
  // Pushes of size 0 at a rate, and every other kind at 0: nothing may be applied.
  c.evaluation.noise.push_rate = 5.0;
  const Genome g = ReferenceGenome(c);
  const Evaluation nominal = Evaluate(g, c);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(ToJson(EvaluateNoisy(g, c, {7, 12, k})).dump(), ToJson(nominal).dump()) << "sample " << k;
  }
}

TEST(EvaluationNoise, EachKindChangesTheReferenceWalkersLife) {
  const Config base = Reference();
  const Genome g = ReferenceGenome(base);
  const Evaluation nominal = Evaluate(g, base);
  struct Kind {
    const char* name;
    void (*set)(NoiseDef&);
  };
  const Kind kinds[] = {
      {"build_error", [](NoiseDef& n) { n.build_error = 0.01; }},
      {"push", [](NoiseDef& n) { n.push_impulse = 1.0, n.push_rate = 1.0; }},
      {"slope", [](NoiseDef& n) { n.slope_sigma_deg = 0.2; }},
  };
  for (const Kind& k : kinds) {
    Config c = base;
    c.evaluation.noise.samples = 1;
    k.set(c.evaluation.noise);
    const Evaluation noisy = EvaluateNoisy(g, c, {1, 0, 0});
    EXPECT_NE(noisy.fitness, nominal.fitness) << k.name;
    EXPECT_NE(noisy.distance, nominal.distance) << k.name;
  }
}

// Pushes of 0.2 N s every 2 s on average and the slope varied by 0.1 degree per step: measured, the
// 16 lives' mean is 0.850 of the nominal fitness (189.3; lives from 55.5 to 188.8, some cut short by
// a fall). The band [0.65, 1) holds that with room for about four standard errors of the mean; it
// fails if the noise is not applied (1 exactly) or is far larger than asked (a push in the wrong
// unit fells the walker in every life).
TEST(EvaluationNoise, TheMeanOverManySamplesOfSmallNoiseStaysNearTheNominalFitness) {
  Config c = Reference();
  c.evaluation.noise = {16, NoiseAggregate::kMean, 0.0, 0.2, 0.5, 0.1};
  const Genome g = ReferenceGenome(c);
  const double nominal = Evaluate(g, c).fitness;
  std::vector<double> f;
  for (int k = 0; k < 16; ++k) f.push_back(EvaluateNoisy(g, c, {1, 0, k}).fitness);
  const double mean = AggregateNoisyFitness(f, NoiseAggregate::kMean);
  for (double x : f) EXPECT_NE(x, nominal);
  EXPECT_GT(mean / nominal, 0.65);
  EXPECT_LT(mean / nominal, 1.0);
}

TEST(EvaluationNoise, ALifeIsAPureFunctionOfItsSampleAndDiffersBetweenSamples) {
  Config c = Reference();
  c.evaluation.noise = {2, NoiseAggregate::kMean, 0.01, 1.0, 1.0, 0.2};
  const Genome g = ReferenceGenome(c);
  const std::string once = ToJson(EvaluateNoisy(g, c, {3, 40, 1})).dump();
  EXPECT_EQ(ToJson(EvaluateNoisy(g, c, {3, 40, 1})).dump(), once);
  // Another sample, another individual (as the same body in a later generation), another run seed.
  EXPECT_NE(ToJson(EvaluateNoisy(g, c, {3, 40, 0})).dump(), once);
  EXPECT_NE(ToJson(EvaluateNoisy(g, c, {3, 41, 1})).dump(), once);
  EXPECT_NE(ToJson(EvaluateNoisy(g, c, {4, 40, 1})).dump(), once);
}

TEST(EvaluationNoise, NoiseStreamsDifferByIndividualSampleAndKind) {
  const std::uint64_t a = NoiseStream(5, 10, 2, NoiseKind::kPush).NextBits();
  EXPECT_EQ(NoiseStream(5, 10, 2, NoiseKind::kPush).NextBits(), a);
  EXPECT_NE(NoiseStream(5, 11, 2, NoiseKind::kPush).NextBits(), a);
  EXPECT_NE(NoiseStream(5, 10, 3, NoiseKind::kPush).NextBits(), a);
  EXPECT_NE(NoiseStream(5, 10, 2, NoiseKind::kSlope).NextBits(), a);
  EXPECT_NE(NoiseStream(6, 10, 2, NoiseKind::kPush).NextBits(), a);
  // Sample 1's build stream is not sample 0's slope stream (the index packs sample and kind).
  EXPECT_NE(NoiseStream(5, 10, 1, NoiseKind::kBuild).NextBits(), NoiseStream(5, 10, 0, NoiseKind::kSlope).NextBits());
}

TEST(EvaluationNoise, BuildErrorsAreAnalyzesDrawOfEveryEvolvedGene) {
  const Config c = Reference();
  const Genome g = ReferenceGenome(c);
  // pdw analyze's build_errors draws sample i from RandomStream(seed, 3, kAnalysis, i)
  // (walker_analysis.cpp, kBuildStream) and builds the body with WithBuildErrors; the formula,
  // written out here from the same stream, must give the same numbers.
  for (std::uint64_t i = 0; i < 4; ++i) {
    RandomStream shared(1, 3, Purpose::kAnalysis, i), mine(1, 3, Purpose::kAnalysis, i);
    const Genome built = WithBuildErrors(g, c, 0.05, shared);
    int moved = 0;
    for (std::size_t j = 0; j < kGeneCount; ++j) {
      const GeneBounds& b = c.genes[j];
      if (!b.evolve) {
        EXPECT_EQ(built.values[j], g.values[j]) << kGenes[j].name << " is fixed and must not move";
        continue;
      }
      const double u = mine.Uniform();
      const double expected = std::clamp(g.values[j] + (2.0 * u - 1.0) * 0.05 * (b.max - b.min), b.min, b.max);
      EXPECT_EQ(built.values[j], expected) << kGenes[j].name;
      EXPECT_LE(std::abs(built.values[j] - g.values[j]), 0.05 * (b.max - b.min)) << kGenes[j].name;
      moved += built.values[j] != g.values[j];
    }
    EXPECT_GT(moved, 5);
  }
  RandomStream zero(1, 3, Purpose::kAnalysis, 0);
  EXPECT_EQ(WithBuildErrors(g, c, 0.0, zero), g);
}

TEST(EvaluationNoise, VariedSlopeIsTheNormalDrawInDegrees) {
  RandomStream a(2, 4, Purpose::kAnalysis, 0), b(2, 4, Purpose::kAnalysis, 0);
  const double slope = 5.0 * std::numbers::pi / 180.0;
  EXPECT_EQ(VariedSlope(slope, 0.2, a), slope + 0.2 * std::numbers::pi / 180.0 * NormalDeviate(b));
  EXPECT_EQ(VariedSlope(slope, 0.0, a), slope);
}

TEST(EvaluationNoise, AggregateIsTheExactMeanOrTheLeast) {
  EXPECT_EQ(AggregateNoisyFitness({0.1, 0.1, 0.1}, NoiseAggregate::kMean), 0.1);
  EXPECT_EQ(AggregateNoisyFitness({1.0, 2.0, 6.0}, NoiseAggregate::kMean), 3.0);
  EXPECT_EQ(AggregateNoisyFitness({1.0, 2.0, 6.0}, NoiseAggregate::kMin), 1.0);
  EXPECT_EQ(AggregateNoisyFitness({4.0, 0.5, 6.0}, NoiseAggregate::kMin), 0.5);
}

}  // namespace
}  // namespace pdw
