// `pdw render` as a user runs it: exit codes, one-line messages, and nothing left under the output
// name after bad input. (It lives beside the renderer's tests rather than in tests/cli/ because it
// needs render_tests' fixtures; it tests src/cli/render_command.cpp.)

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/genes.hpp"
#include "core/genome.hpp"
#include "evo/run_format.hpp"
#include "support/command.hpp"
#include "render/png_io.hpp"

namespace {

namespace fs = std::filesystem;

using CliRun = pdw::testing_support::CommandResult;

CliRun Pdw(const std::string& args) {
  return pdw::testing_support::RunCommand(std::string(PDW_BINARY) + " render " + args);
}

// NOTE: the tests write their own genome (the hand-tuned body first committed as
// configs/genomes/reference.json) so that retuning that file never breaks the render command tests.
constexpr const char* kGenomeText = R"({"description": "render test body", "genes": {
  "r_ini": 0.0, "p_ini": 0.0, "theta_ini": 20.0, "m_h": 5.0, "m_l1": 1.0, "m_l2": 0.5, "m_foot": 0.2,
  "r_l1": 0.03, "r_l2": 0.025, "r_foot": 0.1, "l_l1": 0.4, "l_l2": 0.4, "hip_len": 0.2,
  "k_leg": 10000.0, "c_leg": 50.0, "kappa_hip": 0.05, "C_hip": 0.001, "WH_torso": 0.15, "h_foot": -0.1,
  "foot_x": 0.03}})";

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("pdw_render_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    // A short life keeps the in-process simulation fast.
    Write("short.yaml", "world: {slope_deg: 10}\nsimulation: {max_time: 0.4}\n");
    genome_ = Write("genome.json", kGenomeText);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& name, const std::string& text) {
    const fs::path p = dir_ / name;
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }
  std::string Path(const std::string& name) const { return (dir_ / name).string(); }
  // Expects exit 2, one line containing `message`, and no file under the output name.
  void ExpectInputError(const std::string& args, const std::string& out, const std::string& message) {
    const CliRun r = Pdw(args + " --out " + out);
    EXPECT_EQ(r.code, 2) << r.out;
    EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 1) << r.out;
    EXPECT_FALSE(fs::exists(out));
    for (const auto& e : fs::directory_iterator(dir_)) EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();
  }
  fs::path dir_;
  std::string genome_;  ///< path of the test genome
};

TEST_F(RenderCommand, GenomeAndConfigGiveAPicture) {
  const CliRun r = Pdw("--genome " + genome_ + " --config " + Path("short.yaml") + " --width 64 --height 48 --out " + Path("a.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("llvmpipe"), std::string::npos) << "the GL renderer is logged: " << r.out;
  const pdw::render::Image img = pdw::render::ReadPng(Path("a.png"));
  EXPECT_EQ(img.width, 64);
  EXPECT_EQ(img.height, 48);
}

TEST_F(RenderCommand, RunReplaysTheBestOfAGeneration) {
  Write("run/config.yaml", "world: {slope_deg: 10}\nsimulation: {max_time: 0.4}\n");
  // individuals.csv, written through the run format's own table, with the reference genome twice in
  // generation 3 with different fitness: the fitter is replayed.
  pdw::Individual ind;
  ind.genome = pdw::LoadGenome(genome_, pdw::ParseConfig("world: {slope_deg: 10}\n", "run/config.yaml"));
  ind.id = 0;
  std::string csv = pdw::CsvHeader(pdw::IndividualColumns());
  for (double fitness : {0.5, 0.9}) {
    ind.result.fitness = fitness;
    csv += pdw::CsvRow(pdw::IndividualColumns(), pdw::IndividualSource{3, ind});
    ++ind.id;
  }
  Write("run/individuals.csv", csv);
  const CliRun r = Pdw("--run " + Path("run") + " --generation 3 --width 64 --height 48 --out " + Path("g.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(fs::exists(Path("g.png")));
  ExpectInputError("--run " + Path("run") + " --generation 9", Path("g9.png"), "no individual in generation 9 (the run has generations 3 to 3)");
  ExpectInputError("--run " + Path("run") + " --champion", Path("c.png"), "champion.json: --champion: missing");
}

TEST_F(RenderCommand, MissingRunIsAnInputError) {
  ExpectInputError("--run " + Path("nowhere"), Path("x.mp4"), "not a run directory");
}

TEST_F(RenderCommand, RunWithoutConfigIsAnInputError) {
  fs::create_directories(dir_ / "empty_run");
  ExpectInputError("--run " + Path("empty_run"), Path("x.mp4"), "config.yaml: --run: missing");
}

TEST_F(RenderCommand, CorruptTrajectoryIsAnInputError) {
  const std::string t = Write("bad.jsonl", "{\"format\":\"pdw-trajectory\",\"version\":1,\n");
  ExpectInputError("--trajectory " + t, Path("x.mp4"), "bad.jsonl:1: not a JSON object");
}

TEST_F(RenderCommand, OddVideoDimensionsAreAnInputError) {
  ExpectInputError("--genome " + genome_ + " --config " + Path("short.yaml") + " --width 321 --height 240", Path("x.mp4"),
                   "an mp4 needs even dimensions");
}

TEST_F(RenderCommand, UnknownCameraIsAnInputError) {
  ExpectInputError("--genome " + genome_ + " --config " + Path("short.yaml") + " --camera drone", Path("x.png"),
                   "unknown camera 'drone'");
}

TEST_F(RenderCommand, UnknownX264PresetIsAnInputError) {
  ExpectInputError("--genome " + genome_ + " --config " + Path("short.yaml") + " --x264-preset quick", Path("x.mp4"),
                   "--x264-preset: unknown preset 'quick' (expected ultrafast, superfast,");
  ExpectInputError("--genome " + genome_ + " --config " + Path("short.yaml") + " --x264-preset ultrafast,fast",
                   Path("x.mp4"), "unknown preset 'ultrafast,fast'");
}

// The preset reaches x264: superfast codes the same frames into a smaller file than the default.
TEST_F(RenderCommand, X264PresetReachesTheEncoder) {
  const std::string args = "--genome " + genome_ + " --config " + Path("short.yaml") + " --width 160 --height 120 --hold 0";
  const CliRun quick = Pdw(args + " --out " + Path("quick.mp4"));
  const CliRun small = Pdw(args + " --x264-preset superfast --out " + Path("small.mp4"));
  ASSERT_EQ(quick.code, 0) << quick.out;
  ASSERT_EQ(small.code, 0) << small.out;
  EXPECT_LT(fs::file_size(Path("small.mp4")), fs::file_size(Path("quick.mp4")));
}

TEST_F(RenderCommand, UnknownOutputTypeIsAnInputError) {
  ExpectInputError("--genome " + genome_ + " --config " + Path("short.yaml"), Path("x.gif"), "must end in .mp4");
}

// The left and right halves of a two-panel picture, compared pixel for pixel.
bool HalvesEqual(const pdw::render::Image& img) {
  const int half = img.width / 2;
  for (int y = 0; y < img.height; ++y) {
    if (!std::equal(img.At(0, y), img.At(0, y) + half * 3, img.At(half, y))) return false;
  }
  return true;
}

TEST_F(RenderCommand, SeveralSourcesGiveSideBySidePanelsOnOneClock) {
  Write("steep.yaml", "world: {slope_deg: 30}\nsimulation: {max_time: 0.4}\n");
  const std::string size = " --width 128 --height 48 --camera side --title same --title same";
  // The same body twice: two identical panels.
  CliRun r = Pdw("--genome " + genome_ + " --genome " + genome_ + " --config " + Path("short.yaml") + size + " --out " + Path("same.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(HalvesEqual(pdw::render::ReadPng(Path("same.png"))));
  // One body on two slopes (the same titles, so only the pictures differ): two different panels.
  r = Pdw("--genome " + genome_ + " --config " + Path("short.yaml") + " --config " + Path("steep.yaml") + size + " --out " +
          Path("slopes.png"));
  ASSERT_EQ(r.code, 0) << r.out;
  const pdw::render::Image slopes = pdw::render::ReadPng(Path("slopes.png"));
  EXPECT_EQ(slopes.width, 128);
  EXPECT_FALSE(HalvesEqual(slopes));
  // And as a video.
  r = Pdw("--genome " + genome_ + " --config " + Path("short.yaml") + " --config " + Path("steep.yaml") +
          " --width 128 --height 48 --hold 0 --out " + Path("slopes.mp4"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("2 panels"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(Path("slopes.mp4")));
}

TEST_F(RenderCommand, BadSourcesAreOneLineInputErrors) {
  const std::string two = "--genome " + genome_ + " --genome " + genome_;
  const std::string configs3 = " --config " + Path("short.yaml") + " --config " + Path("short.yaml") + " --config " + Path("short.yaml");
  ExpectInputError(two + configs3, Path("x.mp4"), "2 genomes and 3 configs");
  ExpectInputError(two + " --config " + Path("short.yaml") + " --filmstrip", Path("x.png"), "--filmstrip: draws one life");
  ExpectInputError(two + " --config " + Path("short.yaml") + " --title only", Path("x.png"), "--title: give one --title per source (2)");
  ExpectInputError("--genome " + genome_ + " --genome " + Path("none.json") + " --config " + Path("short.yaml"), Path("x.mp4"),
                   "none.json");
  ExpectInputError("--genome " + genome_ + " --config " + Path("short.yaml") + " --run " + Path("nowhere"), Path("x.mp4"),
                   "not a run directory");
  ExpectInputError("--config " + Path("short.yaml"), Path("x.png"), "--genome and --config go together");
}

TEST_F(RenderCommand, OtherRejectedOptionsNameTheProblem) {
  const std::string ref = "--genome " + genome_ + " --config " + Path("short.yaml");
  ExpectInputError(ref + " --filmstrip", Path("x.mp4"), "--filmstrip: makes a picture");
  ExpectInputError("--genome " + genome_, Path("x.png"), "--genome and --config go together");
  ExpectInputError(ref + " --fps 0", Path("x.mp4"), "--fps: 0 is out of range [1, 240]");
  ExpectInputError(ref + " --time 99", Path("x.png"), "--time: outside the life");
  ExpectInputError("--trajectory " + Path("none.jsonl"), Path("x.png"), "cannot open the trajectory file");
  ExpectInputError(ref + " --generation 2", Path("x.png"), "--generation: needs --run");
}

}  // namespace
