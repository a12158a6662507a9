// The MP4 writer, checked by decoding the file back with libavformat/libavcodec.

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "render/decoded_video.hpp"
#include "render/reference_scene.hpp"
#include "render/renderer.hpp"
#include "render/video_encoder.hpp"

namespace pdw::render {
namespace {

using testing_support::Decode;
using testing_support::Decoded;

std::filesystem::path TempDir() {
  const auto dir = std::filesystem::temp_directory_path() / ("pdw_video_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

double MeanAbsDiff(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b) {
  double s = 0;
  for (std::size_t i = 0; i < a.size(); ++i) s += std::abs(int(a[i]) - int(b[i]));
  return s / a.size();
}

// BT.601 limited range from its definition: Y = 16 + 219 (0.299 R + 0.587 G + 0.114 B), U and V =
// 128 + 224 (B - Y') / 1.772 and 128 + 224 (R - Y') / 1.402, with R, G, B, Y' in [0, 1].
std::array<double, 3> Bt601(double r, double g, double b) {
  r /= 255;
  g /= 255;
  b /= 255;
  const double y = 0.299 * r + 0.587 * g + 0.114 * b;
  return {16 + 219 * y, 128 + 224 * (b - y) / 1.772, 128 + 224 * (r - y) / 1.402};
}

TEST(RgbToYuv420, GivesBt601LimitedRangeWithTheBlockMeanAsChroma) {
  // Four 2x2 blocks: red, green, blue and white/black mixed; then each plane against the definition.
  Image img(4, 4);
  const std::uint8_t colours[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {200, 120, 40}};
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const int block = (y / 2) * 2 + x / 2;
      std::copy_n(colours[block], 3, img.At(x, y));
    }
  }
  // The last block: one pixel black, so its chroma is the mean of three (200,120,40) and a black.
  std::fill_n(img.At(3, 3), 3, 0);
  std::vector<std::uint8_t> yp(16), up(4), vp(4);
  std::uint8_t* planes[3] = {yp.data(), up.data(), vp.data()};
  const int strides[3] = {4, 2, 2};
  RgbToYuv420(img, planes, strides);
  for (int y = 0; y < 4; ++y) {
    for (int x = 0; x < 4; ++x) {
      const std::uint8_t* p = img.At(x, y);
      EXPECT_NEAR(yp[y * 4 + x], Bt601(p[0], p[1], p[2])[0], 1.0) << x << "," << y;
    }
  }
  for (int block = 0; block < 4; ++block) {
    const int bx = (block % 2) * 2, by = (block / 2) * 2;
    double r = 0, g = 0, b = 0;
    for (int k = 0; k < 4; ++k) {
      r += img.At(bx + k % 2, by + k / 2)[0] / 4.0;
      g += img.At(bx + k % 2, by + k / 2)[1] / 4.0;
      b += img.At(bx + k % 2, by + k / 2)[2] / 4.0;
    }
    const auto yuv = Bt601(r, g, b);
    EXPECT_NEAR(up[block], yuv[1], 1.0) << "U of block " << block;
    EXPECT_NEAR(vp[block], yuv[2], 1.0) << "V of block " << block;
  }
}

// The conversion's loops are vectorised (render/vector_clones.hpp) and only engage on rows wider
// than a vector: a 1282 x 6 picture of pseudo-random bytes (1282 = 40 vectors of 32 and an odd
// remainder) must give exactly the bytes of the fixed-point formula taken pixel by pixel.
TEST(RgbToYuv420, WideRowsGiveTheFormulaByteForByte) {
  constexpr int kW = 1282, kH = 6;
  Image img(kW, kH);
  std::uint32_t state = 12345;
  for (std::uint8_t& byte : img.rgb) {
    state = state * 1664525u + 1013904223u;
    byte = std::uint8_t(state >> 24);
  }
  // Saturated corners: the largest sums the 16-bit column sums must hold.
  std::fill_n(img.At(0, 0), 6, 255);
  std::fill_n(img.At(0, 1), 6, 255);
  const int strides[3] = {kW + 4, kW / 2 + 3, kW / 2 + 3};  // padded rows, as FFmpeg's are
  std::vector<std::uint8_t> yp(static_cast<std::size_t>(strides[0] * kH));
  std::vector<std::uint8_t> up(static_cast<std::size_t>(strides[1] * kH / 2));
  std::vector<std::uint8_t> vp(up.size());
  std::uint8_t* planes[3] = {yp.data(), up.data(), vp.data()};
  RgbToYuv420(img, planes, strides);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) {
      const std::uint8_t* p = img.At(x, y);
      const int expected = ((66 * p[0] + 129 * p[1] + 25 * p[2] + 128) >> 8) + 16;
      ASSERT_EQ(yp[std::size_t(y) * strides[0] + x], expected) << "Y at " << x << "," << y;
    }
  }
  for (int y = 0; y < kH / 2; ++y) {
    for (int x = 0; x < kW / 2; ++x) {
      int s[3] = {0, 0, 0};
      for (int k = 0; k < 4; ++k) {
        for (int c = 0; c < 3; ++c) s[c] += img.At(2 * x + k % 2, 2 * y + k / 2)[c];
      }
      const int u = ((-38 * s[0] - 74 * s[1] + 112 * s[2] + 512) >> 10) + 128;
      const int v = ((112 * s[0] - 94 * s[1] - 18 * s[2] + 512) >> 10) + 128;
      ASSERT_EQ(up[std::size_t(y) * strides[1] + x], u) << "U at " << x << "," << y;
      ASSERT_EQ(vp[std::size_t(y) * strides[2] + x], v) << "V at " << x << "," << y;
    }
  }
}

TEST(Mp4Encoder, ReferenceWalkDecodesBackFrameForFrame) {
  RenderSettings rs;
  rs.width = 160;
  rs.height = 120;
  Renderer renderer(rs);
  const auto path = (TempDir() / "walk.mp4").string();
  VideoSettings vs;
  vs.fps = 30;
  // 1 s of walking at 30 fps is 31 frames (t = 0 .. 1 s), plus a 0.5 s hold of 15 frames.
  const long long frames = renderer.Video(ReferenceWalk(1.0, 60.0), CameraMode::kSide, path, vs, Overlay{}, 0.5);
  ASSERT_EQ(frames, 46);
  const Decoded d = Decode(path);
  EXPECT_EQ(d.codec, "h264");
  EXPECT_EQ(d.width, 160);
  EXPECT_EQ(d.height, 120);
  ASSERT_EQ(d.luma.size(), 46u);
  EXPECT_NEAR(d.duration, 46.0 / 30.0, 1e-3);
  // The walk moves; the hold does not.
  EXPECT_GT(MeanAbsDiff(d.luma[0], d.luma[30]), 2.0);
  EXPECT_LT(MeanAbsDiff(d.luma[40], d.luma[45]), 1.0);
}

TEST(RendererVideo, SameFramesWithOneOrTwoRenderThreads) {
  // Frames rendered by a helper context on another thread must be the same pictures, in order.
  std::vector<Decoded> runs;
  for (int threads : {1, 2}) {
    RenderSettings rs;
    rs.width = 96;
    rs.height = 64;
    rs.video_threads = threads;
    Renderer renderer(rs);
    const auto path = (TempDir() / ("threads" + std::to_string(threads) + ".mp4")).string();
    renderer.Video(ReferenceWalk(0.5, 60.0), CameraMode::kTracking, path, VideoSettings{}, Overlay{}, 0.0);
    runs.push_back(Decode(path));
  }
  ASSERT_EQ(runs[0].luma.size(), 16u);
  EXPECT_EQ(runs[0].luma, runs[1].luma);
}

// Mean |a - b| over the columns [x0, x1) of two luma planes `width` wide.
double MeanAbsDiffColumns(const std::vector<std::uint8_t>& a, const std::vector<std::uint8_t>& b, int width, int x0,
                          int x1) {
  double s = 0;
  long n = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const int x = int(i % std::size_t(width));
    if (x < x0 || x >= x1) continue;
    s += std::abs(int(a[i]) - int(b[i]));
    ++n;
  }
  return s / double(n);
}

TEST(RendererVideo, PanelsShareOneClockAndAnEndedLifeHoldsItsLastFrame) {
  RenderSettings rs;
  rs.width = 160;
  rs.height = 60;
  Renderer renderer(rs);
  const Trajectory long_life = ReferenceWalk(1.0, 60.0), short_life = ReferenceWalk(0.5, 60.0);
  Overlay none;
  none.enabled = false;
  const auto path = (TempDir() / "panels.mp4").string();
  VideoSettings vs;
  vs.fps = 30;
  // The shorter life first: the clock must come from the longest, not from the first.
  const long long frames = renderer.Video({{&short_life, none}, {&long_life, none}}, CameraMode::kSide, path, vs, 0.0);
  // The clock runs to the end of the longer life: 1 s at 30 fps, 31 frames.
  ASSERT_EQ(frames, 31);
  const Decoded d = Decode(path);
  ASSERT_EQ(d.luma.size(), 31u);
  ASSERT_EQ(LayoutPanels(2, 160, 60).width, 80);
  // Both walk in the first half second.
  EXPECT_GT(MeanAbsDiffColumns(d.luma[0], d.luma[15], 160, 0, 80), 2.0);
  EXPECT_GT(MeanAbsDiffColumns(d.luma[0], d.luma[15], 160, 80, 160), 2.0);
  // Then the right keeps walking and the left, whose life ended at 0.5 s, holds its last frame.
  EXPECT_LT(MeanAbsDiffColumns(d.luma[16], d.luma[30], 160, 0, 80), 1.0);
  EXPECT_GT(MeanAbsDiffColumns(d.luma[16], d.luma[30], 160, 80, 160), 2.0);
}

TEST(Mp4Encoder, IndexIsAtTheFrontForFastStart) {
  const auto path = (TempDir() / "fast.mp4").string();
  VideoSettings vs;
  vs.width = 32;
  vs.height = 32;
  Mp4Encoder enc(path, vs);
  for (int i = 0; i < 5; ++i) {
    Image img(32, 32);
    std::fill(img.rgb.begin(), img.rgb.end(), std::uint8_t(i * 40));
    enc.Add(img);
  }
  enc.Finish();
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto moov = bytes.find("moov"), mdat = bytes.find("mdat");
  ASSERT_NE(moov, std::string::npos);
  ASSERT_NE(mdat, std::string::npos);
  EXPECT_LT(moov, mdat);
}

TEST(Mp4Encoder, RejectsOddDimensionsAndLeavesNoFile) {
  const auto path = (TempDir() / "odd.mp4").string();
  VideoSettings vs;
  vs.width = 161;
  vs.height = 120;
  try {
    Mp4Encoder enc(path, vs);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("must be positive and even"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(path));
}

TEST(Mp4Encoder, UnfinishedVideoLeavesNothingUnderItsName) {
  const auto dir = TempDir() / "unfinished";
  std::filesystem::create_directories(dir);
  {
    VideoSettings vs;
    vs.width = 32;
    vs.height = 32;
    Mp4Encoder enc((dir / "v.mp4").string(), vs);
    enc.Add(Image(32, 32));
    // No Finish(): as if rendering had thrown.
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

}  // namespace
}  // namespace pdw::render
