// The search comparison's page (reports/search_summary.hpp): runs grouped by algorithm and
// setting, the median and spread over seeds at each evaluation count up to the shortest run, the
// success rates, and run names that reach the page only as text.

#include "reports/search_summary.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "report_test_support.hpp"

namespace pdw::reports {
namespace {

namespace fs = std::filesystem;
using namespace testing_support;

SearchRunResult Judged(const std::string& name, const std::string& group, std::vector<std::pair<std::int64_t, double>> trace,
                    std::int64_t walker = -1) {
  SearchRunResult r;
  r.run = name;
  r.group = group;
  r.trace = std::move(trace);
  r.evaluations = r.trace.empty() ? 0 : r.trace.back().first;
  r.best_certified_steps = r.trace.empty() ? 0 : r.trace.back().second;
  r.first_walker = walker;
  r.wall_time = 10;
  return r;
}

TEST(SearchSummary, MedianAndSpreadPerGroupUpToItsShortestRun) {
  const std::vector<SearchRunResult> runs = {
      Judged("a1", "ga, 25 deg", {{10, 0}, {20, 1}, {30, 4}, {40, 4}}),
      Judged("b1", "cmaes, 25 deg", {{10, 2}, {20, 2}}, 17),
      Judged("a2", "ga, 25 deg", {{10, 1}, {20, 3}, {30, 3}}, 25),
      Judged("a3", "ga, 25 deg", {{10, 0}, {20, 0}, {30, 8}, {40, 9}}),
      Judged("a4", "ga, 25 deg", {{10, 5}, {20, 5}, {30, 5}, {40, 5}})};
  const std::vector<SearchGroup> groups = GroupSearchRuns(runs);
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].name, "ga, 25 deg");  // in the order first seen
  EXPECT_EQ(groups[0].runs.size(), 4u);
  EXPECT_EQ(groups[0].walkers, 1);
  EXPECT_EQ(groups[1].walkers, 1);
  // a2 stops at 30 evaluations: the group is compared at 10, 20 and 30 only.
  ASSERT_EQ(groups[0].trace.size(), 3u);
  const SearchTracePoint& p20 = groups[0].trace[1];
  EXPECT_EQ(p20.evaluations, 20);
  EXPECT_DOUBLE_EQ(p20.median, 2.0);  // of 1, 3, 0, 5: the mean of the middle two
  EXPECT_DOUBLE_EQ(p20.lowest, 0.0);
  EXPECT_DOUBLE_EQ(p20.highest, 5.0);
  EXPECT_DOUBLE_EQ(groups[0].trace[2].median, 4.5);  // of 4, 3, 8, 5
  ASSERT_EQ(groups[1].trace.size(), 2u);
  EXPECT_DOUBLE_EQ(groups[1].trace[0].median, 2.0);  // one run is its own median
}

TEST(SearchSummary, PageHoldsTheFigureTheRatesAndRunNamesAsText) {
  const fs::path dir = FreshDir("search_page");
  const std::vector<SearchRunResult> runs = {
      Judged("runs/<script>alert(1)</script>", "ga, slope evolved", {{8, 0}, {16, 1}}, 12),
      Judged("runs/b'$(touch x)", "ga, slope evolved", {{8, 0.5}, {16, 0.5}}),
      Judged("runs/c", "map_elites, slope evolved", {{8, 2}, {16, 3}})};
  WriteSearchComparisonPage(dir.string(), runs, 16);
  for (const char* f : {"index.html", "search_certified.png", "search_certified.svg", "search_certified.gp",
                        "search_certified_1.csv", "search_certified_2.csv"}) {
    EXPECT_GT(fs::file_size(dir / f), 30u) << f;
  }
  const std::string page = ReadText(dir / "index.html");
  EXPECT_EQ(page.find("<script>"), std::string::npos);
  EXPECT_NE(page.find("&lt;script&gt;alert(1)&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(page.find("<td>ga, slope evolved</td><td class=\"num\">2</td><td class=\"num\">1 of 2</td>"),
            std::string::npos)
      << page;
  const Csv ga = ReadCsv(dir / "search_certified_1.csv");
  ASSERT_EQ(ga.rows.size(), 2u);
  EXPECT_DOUBLE_EQ(ga.At(1, "median"), 0.75);
  EXPECT_DOUBLE_EQ(ga.At(1, "highest"), 1.0);
}

}  // namespace
}  // namespace pdw::reports
