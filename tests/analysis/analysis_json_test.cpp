// The JSON of the analysis results: the keys `pdw analyze --json` prints and their values.

#include "analysis/analysis_json.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "known_maps.hpp"

namespace pdw {
namespace {

TEST(AnalysisJson, FixedPointAndFloquetCarryTheIssuesKeys) {
  NewtonOptions o;
  o.period = 2;
  const FixedPoint f = FindFixedPoint(known::LogisticMap(3.2), Eigen::VectorXd::Constant(1, 0.78), o);
  ASSERT_TRUE(f.converged);
  const nlohmann::json j = ToJson(f);
  EXPECT_EQ(j.at("converged"), true);
  EXPECT_EQ(j.at("period"), 2);
  EXPECT_EQ(j.at("iterations"), f.iterations);
  EXPECT_EQ(j.at("state").size(), 1u);
  EXPECT_DOUBLE_EQ(j.at("state")[0].get<double>(), f.state[0]);
  EXPECT_DOUBLE_EQ(j.at("residual").get<double>(), f.residual);
  EXPECT_FALSE(j.contains("failure"));

  Floquet q;
  q.multipliers = {{0.2, 0.6}, {0.2, -0.6}, {-0.3, 0}};
  q.max_abs = std::abs(q.multipliers[0]);
  q.stable = true;
  q.neutral = {{"heading", 1, 0.9999, 1e-9}};
  const nlohmann::json m = ToJson(q);
  EXPECT_EQ(m.at("multipliers"), nlohmann::json::parse("[[0.2, 0.6], [0.2, -0.6], [-0.3, 0.0]]"));
  EXPECT_EQ(m.at("stable"), true);
  EXPECT_DOUBLE_EQ(m.at("max_abs").get<double>(), q.max_abs);
  EXPECT_EQ(m.at("neutral")[0].at("name"), "heading");
  EXPECT_DOUBLE_EQ(m.at("neutral")[0].at("measured").get<double>(), 0.9999);
}

TEST(AnalysisJson, AFailedSearchSaysWhyAndItsInfiniteResidualIsNull) {
  const known::RimlessWheel w;
  const nlohmann::json j = ToJson(FindFixedPoint(w.Map(), Eigen::Vector2d(0, 0), {}));
  EXPECT_EQ(j.at("converged"), false);
  EXPECT_EQ(j.at("failure"), "map_failed");
  EXPECT_TRUE(j.at("residual").is_number());  // +inf is kept in the json value ...
  EXPECT_EQ(nlohmann::json::parse(j.dump()).at("residual"), nullptr);  // ... and printed as null
}

TEST(AnalysisJson, ContinuationListsPointsAndBifurcations) {
  const StrideMapFamily family = [](double r) { return known::LogisticMap(r); };
  ContinuationOptions o;
  o.transients = 2000;
  o.returns = 8;
  const Continuation c = Continue(family, {2.9, 3.1}, Eigen::VectorXd::Constant(1, 0.6), o);
  const nlohmann::json j = ToJson(c);
  ASSERT_EQ(j.at("points").size(), 2u);
  EXPECT_EQ(j.at("points")[1].at("attractor_period"), 2);
  EXPECT_EQ(j.at("points")[1].at("returns").size(), 8u);
  EXPECT_EQ(j.at("points")[0].at("fixed_point").at("period"), 1);
  EXPECT_EQ(j.at("points")[1].at("attractor_orbit").at("period"), 2);
  EXPECT_EQ(j.at("points")[1].at("attractor_orbit").at("converged"), true);
  EXPECT_EQ(j.at("points")[1].at("attractor_floquet").at("stable"), true);
  ASSERT_EQ(j.at("bifurcations").size(), 1u);
  EXPECT_EQ(j.at("bifurcations")[0].at("kind"), "flip");
  EXPECT_NEAR(j.at("bifurcations")[0].at("estimate").get<double>(), 3.0, 1e-8);
}

}  // namespace
}  // namespace pdw
