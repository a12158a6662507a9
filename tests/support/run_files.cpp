#include "support/run_files.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "util/fnv1a.hpp"

namespace pdw::testing_support {

void ExpectSameRun(const std::filesystem::path& a, const std::filesystem::path& b) {
  if (!std::filesystem::exists(b / "champion.json")) {
    ADD_FAILURE() << b << " holds no champion.json (the run did not finish)";
    return;
  }
  EXPECT_EQ(ReadFile(a / "individuals.csv"), ReadFile(b / "individuals.csv")) << a << " vs " << b;
  EXPECT_EQ(ReadFile(a / "champion.json"), ReadFile(b / "champion.json")) << a << " vs " << b;
  EXPECT_EQ(ReadFile(a / "config.yaml"), ReadFile(b / "config.yaml")) << a << " vs " << b;
  EXPECT_EQ(WithoutLastColumn(ReadFile(a / "generations.csv")), WithoutLastColumn(ReadFile(b / "generations.csv")))
      << a << " vs " << b;
}

void ExpectSameRunAndCheckpoint(const std::filesystem::path& a, const std::filesystem::path& b) {
  ExpectSameRun(a, b);
  if (!std::filesystem::exists(a / "checkpoint.json") || !std::filesystem::exists(b / "checkpoint.json")) {
    ADD_FAILURE() << a << " or " << b << " holds no checkpoint.json";
    return;
  }
  const nlohmann::json sa = nlohmann::json::parse(ReadFile(a / "checkpoint.json")).at("state");
  const nlohmann::json sb = nlohmann::json::parse(ReadFile(b / "checkpoint.json")).at("state");
  EXPECT_EQ(sa.at("algorithm_state"), sb.at("algorithm_state")) << a << " vs " << b;
  EXPECT_EQ(sa.at("champion"), sb.at("champion")) << a << " vs " << b;
}

void ForgeCheckpoint(const std::filesystem::path& dir, const std::function<void(nlohmann::json& state)>& forge) {
  nlohmann::json j = nlohmann::json::parse(ReadFile(dir / "checkpoint.json"));
  forge(j["state"]);
  j["checksum"] = Fnv1a(j["state"].dump());
  std::ofstream(dir / "checkpoint.json", std::ios::binary) << j.dump() + "\n";
}

}  // namespace pdw::testing_support
