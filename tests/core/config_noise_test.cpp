// The evaluation.noise section of a config (core/config.hpp, NoiseDef): read and written back,
// left out of a resolved config.yaml when it is the default, and its bad values refused with the
// file, the line, the key and the range.

#include <gtest/gtest.h>

#include <string>

#include "core/config.hpp"
#include "core/input_error.hpp"

namespace pdw {
namespace {

std::string ErrorOf(const std::string& yaml) {
  try {
    ParseConfig(yaml, "noise.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConfigNoise, IsReadAndWrittenBack) {
  const Config c = ParseConfig(
      "evaluation:\n"
      "  noise:\n"
      "    samples: 4\n"
      "    aggregate: min\n"
      "    build_error: 0.02\n"
      "    push_impulse: 1.5\n"
      "    push_rate: 0.5\n"
      "    slope_sigma_deg: 0.3\n",
      "noise.yaml");
  const NoiseDef& n = c.evaluation.noise;
  EXPECT_EQ(n.samples, 4);
  EXPECT_EQ(n.aggregate, NoiseAggregate::kMin);
  EXPECT_EQ(n.build_error, 0.02);
  EXPECT_EQ(n.push_impulse, 1.5);
  EXPECT_EQ(n.push_rate, 0.5);
  EXPECT_EQ(n.slope_sigma_deg, 0.3);
  const std::string yaml = ToYaml(c);
  EXPECT_NE(yaml.find("evaluation:"), std::string::npos) << yaml;
  EXPECT_EQ(ParseConfig(yaml, "resolved.yaml"), c);
}

TEST(ConfigNoise, ADefaultSectionIsNotWritten) {
  EXPECT_EQ(ToYaml(Config::Defaults()).find("\nevaluation:"), std::string::npos);
  // Given but the default, it is not written either: the resolved file is the one without it.
  const Config c = ParseConfig("evaluation: {noise: {samples: 0}}\n", "noise.yaml");
  EXPECT_EQ(ToYaml(c), ToYaml(Config::Defaults()));
  // A size given with samples 0 is a setting, and is written (and read back) as one.
  const Config sized = ParseConfig("evaluation: {noise: {build_error: 0.1}}\n", "noise.yaml");
  EXPECT_NE(ToYaml(sized).find("build_error: 0.1"), std::string::npos);
}

TEST(ConfigNoise, RefusesValuesOutOfRangeWithFileLineKeyAndRange) {
  EXPECT_EQ(ErrorOf("evaluation:\n  noise:\n    samples: 1001\n"),
            "noise.yaml:3: evaluation.noise.samples: 1001 is out of range [0, 1000]");
  EXPECT_EQ(ErrorOf("evaluation:\n  noise:\n    samples: 2\n    push_impulse: -1\n"),
            "noise.yaml:4: evaluation.noise.push_impulse: -1 is out of range [0, 100] N s");
  EXPECT_EQ(ErrorOf("evaluation:\n  noise:\n    slope_sigma_deg: 6\n"),
            "noise.yaml:3: evaluation.noise.slope_sigma_deg: 6 is out of range [0, 5] degree");
  EXPECT_EQ(ErrorOf("evaluation:\n  noise:\n    aggregate: median\n"),
            "noise.yaml:3: evaluation.noise.aggregate: 'median' is not one of: mean, min");
  EXPECT_NE(ErrorOf("evaluation:\n  noise:\n    sample: 3\n").find("noise.yaml:3: evaluation.noise.sample: unknown key"),
            std::string::npos);
  EXPECT_EQ(ErrorOf("evaluaton: {}\n"),
            "noise.yaml:1: evaluaton: unknown key; allowed: world, simulation, body, fitness, evolution, evaluation, genes");
}

TEST(ConfigNoise, RefusesNoiseBesideLaunchRefinement) {
  EXPECT_EQ(ErrorOf("evolution: {refine_launch: true}\nevaluation:\n  noise:\n    samples: 3\n"),
            "noise.yaml:4: evaluation.noise.samples: 3 noisy samples cannot be combined with "
            "evolution.refine_launch: true; set samples to 0 or refine_launch to false");
}

}  // namespace
}  // namespace pdw
