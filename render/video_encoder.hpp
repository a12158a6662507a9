#pragma once
// MP4 video through FFmpeg's libraries: H.264 (libx264), yuv420p, constant-quality (CRF), timestamps
// in frames of 1/fps, and "fast start" (the index at the front, so browsers can play it while it
// downloads). The file is written under a temporary name and renamed into place by Finish(), so a
// failure never leaves a half-written video under the output name.

#include <cstdint>
#include <memory>
#include <string>

#include "render/image.hpp"

namespace pdw::render {

struct VideoSettings {
  int width = 1280;         ///< must be even (yuv420p halves the chroma planes) (unit: px)
  int height = 720;         ///< must be even (unit: px)
  int fps = 30;             ///< frames per second of video (range [1, 240])
  int crf = 20;             ///< x264 constant rate factor: 0 lossless .. 51 worst; 18-23 is visually good
  /// x264's threads. NOTE: fixed, not x264's default of 1.5 per core: with more threads x264 codes
  /// the frames differently (8 threads changed 2.4 million of a 2.5 MB video's bytes), so the default made the
  /// file depend on the machine's core count. 3 is what the default gave on the 2 cores pdw is
  /// tuned on, so those files are unchanged; the encoder is not the video's critical path.
  int threads = 3;
  /// x264 speed preset, one of kX264Presets. NOTE: ultrafast, not superfast (before session 5):
  /// half the encoder's CPU (5.7 against 11.2 ms a 720p frame) for the same luma PSNR within
  /// 0.24 dB at the same CRF, in files 1.8 to 2.7 times larger (docs/benchmarks.md, "session 5");
  /// `pdw render --x264-preset superfast` gives the smaller files.
  std::string preset = "ultrafast";
};

/// x264's speed presets, quickest first, as one comma-separated list (for messages).
inline constexpr const char* kX264Presets =
    "ultrafast, superfast, veryfast, faster, fast, medium, slow, slower, veryslow, placebo";
/// Whether `name` is one of kX264Presets.
bool IsX264Preset(const std::string& name);

/// RGB (full range) to YUV 4:2:0, BT.601 limited range: Y per pixel, U and V from the mean of each
/// 2 x 2 block, into three planes with the given strides (unit: bytes). `img` must have even sizes.
/// NOTE: written here rather than through libswscale, which did the same conversion at about
/// 3 ms a 720p frame (its general scaling path: 7.7% of a video's CPU in a profile); this loop
/// takes a fraction of that (docs/benchmarks.md, "## Renderer").
void RgbToYuv420(const Image& img, std::uint8_t* const planes[3], const int strides[3]);

/// Owns the FFmpeg muxer and encoder. Call Add() for each frame, then Finish(); the
/// destructor only cleans up (and removes the temporary if Finish() was never reached).
/// Not thread-safe; x264 itself uses several threads.
class Mp4Encoder {
 public:
  /// Opens the encoder. Throws std::invalid_argument for odd or non-positive dimensions or a bad
  /// fps, std::runtime_error if libx264 is missing or the file cannot be created.
  Mp4Encoder(const std::string& path, const VideoSettings& settings);
  ~Mp4Encoder();
  Mp4Encoder(const Mp4Encoder&) = delete;
  Mp4Encoder& operator=(const Mp4Encoder&) = delete;

  /// Encodes one frame (its size must match the settings); it lasts 1/fps.
  void Add(const Image& frame);
  /// Flushes the encoder, writes the index and renames the file into place. Throws on failure.
  void Finish();

  long long frames() const { return frames_; }
  /// CPU time this encoder's caller spent converting RGB to YUV in Add() (unit: s): the colour
  /// conversion's share of a video, for the benchmarks.
  double convert_seconds() const { return convert_seconds_; }

 private:
  struct Av;
  void Drain(bool flush);
  std::unique_ptr<Av> av_;
  std::string path_, tmp_;
  VideoSettings settings_;
  long long frames_ = 0;
  double convert_seconds_ = 0;
  bool finished_ = false;
};

}  // namespace pdw::render
