// Every config shipped in configs/ passes its search's rules (ValidateForSearch: CMA-ES's genes,
// the portfolio's population, MAP-Elites' axes...), which the parser alone does not check
// (ConfigRoundTrip.EveryFileInConfigsResolvesAndReadsBackUnchanged loads and round-trips each):
// a broken one would otherwise surface only when a user runs the make target that uses it.

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/input_error.hpp"
#include "evo/search_algorithm.hpp"
#include "sim/sim_fixtures.hpp"

namespace fs = std::filesystem;

namespace pdw {
namespace {

std::vector<fs::path> ShippedConfigs() {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(testing_support::SourcePath("configs"))) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  return files;
}

TEST(ShippedConfigs, EveryOneLoadsAndPassesItsSearchsRules) {
  const std::vector<fs::path> files = ShippedConfigs();
  // The count guards the walk itself: a wrong root would pass with no file checked.
  EXPECT_GE(files.size(), 30u);
  for (const fs::path& f : files) {
    try {
      const Config c = LoadConfig(f.string());
      ValidateForSearch(c);
    } catch (const InputError& e) {
      ADD_FAILURE() << f << ": " << e.what();
    }
  }
}

}  // namespace
}  // namespace pdw
