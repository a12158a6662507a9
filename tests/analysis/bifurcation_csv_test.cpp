// bifurcation.csv: the header from the column table, one row per return, values that read back.

#include "analysis/bifurcation_csv.hpp"

#include <gtest/gtest.h>

#include <sstream>

#include "known_maps.hpp"

namespace pdw {
namespace {

std::vector<std::vector<std::string>> Parse(const std::string& csv) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(csv);
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

TEST(BifurcationCsv, OneRowPerReturnWithTheBranchBesideIt) {
  const StrideMapFamily family = [](double r) { return known::LogisticMap(r); };
  ContinuationOptions o;
  o.transients = 2000;
  o.returns = 8;
  const Continuation c = Continue(family, {2.9, 3.2}, Eigen::VectorXd::Constant(1, 0.6), o);
  const auto rows = Parse(BifurcationCsv(c));
  ASSERT_EQ(rows.size(), 1u + 8 + 8);
  ASSERT_EQ(rows[0].size(), std::size(kBifurcationColumns));
  EXPECT_EQ(rows[0][0], "parameter");
  EXPECT_EQ(rows[0][9], "stride_variable");
  for (std::size_t i = 1; i < rows.size(); ++i) ASSERT_EQ(rows[i].size(), rows[0].size()) << i;
  // r = 2.9: stable period 1, every return at 1 - 1/r.
  EXPECT_EQ(std::stod(rows[1][0]), 2.9);
  EXPECT_EQ(rows[1][1], "1");
  EXPECT_EQ(rows[1][5], "1");
  EXPECT_EQ(rows[1][6], "1");
  EXPECT_EQ(rows[8][8], "7");
  EXPECT_NEAR(std::stod(rows[1][9]), known::LogisticFixedPoint(2.9), 1e-12);
  // r = 3.2: the branch is unstable (|2 - r| = 1.2), the attractor alternates between x+ and x-.
  EXPECT_EQ(rows[9][5], "0");
  EXPECT_NEAR(std::stod(rows[9][4]), 1.2, 1e-8);
  EXPECT_EQ(rows[9][6], "2");
  EXPECT_NEAR(std::abs(std::stod(rows[9][9]) - std::stod(rows[10][9])),
              known::LogisticTwoCycle(3.2, +1) - known::LogisticTwoCycle(3.2, -1), 1e-9);
  // Numbers read back to the same bits.
  EXPECT_EQ(std::stod(rows[10][9]), c.points[1].returns[1]);
}

TEST(BifurcationCsv, APointThatFellHasOneRowWithEmptyCells) {
  const StrideMapFamily family = [](double slope) {
    known::RimlessWheel w;
    w.slope = slope;
    return w.Map();
  };
  ContinuationOptions o;
  const Continuation c = Continue(family, {0.001}, Eigen::Vector2d(0.5, 0), o);
  const auto rows = Parse(BifurcationCsv(c));
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(rows[1].size(), rows[0].size());
  EXPECT_EQ(rows[1][1], "0");    // not converged
  EXPECT_EQ(rows[1][3], "inf");  // the map failed at the guess
  EXPECT_EQ(rows[1][4], "");     // no multipliers
  EXPECT_EQ(rows[1][7], "1");    // fell
  EXPECT_EQ(rows[1][8], "");
  EXPECT_EQ(rows[1][9], "");
}

}  // namespace
}  // namespace pdw
