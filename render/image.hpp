#pragma once
// An 8-bit RGB picture in memory, rows top to bottom (the way PNG and video store them). OpenGL's
// bottom-up rows are turned into this order in exactly one place: Framebuffer::Read().

#include <cstdint>
#include <vector>

namespace pdw::render {

/// RGB, 8 bits per channel, row-major, top row first. Value type; not thread-safe to mutate.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< width * height * 3 bytes

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}

  std::uint8_t* At(int x, int y) { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
  const std::uint8_t* At(int x, int y) const { return &rgb[(static_cast<std::size_t>(y) * width + x) * 3]; }
};

/// Copies `src` into `dst` with its top-left corner at (x, y), clipped to `dst`.
void Blit(const Image& src, Image& dst, int x, int y);

/// Fills a rectangle with `rgb` blended at `alpha` (0..1), clipped to the image.
void FillRect(Image& img, int x, int y, int w, int h, const std::uint8_t rgb[3], double alpha);

/// Box-filter shrink by an integer factor (for thumbnails).
Image Downsample(const Image& src, int factor);

/// How two images of the same size differ. Throws std::invalid_argument if the sizes differ.
struct ImageDiff {
  double psnr = 0;             ///< peak signal-to-noise ratio over all channels (unit: dB; inf if equal)
  int max_channel_diff = 0;    ///< largest |a - b| of any channel (0..255)
  double fraction_over = 0;    ///< fraction of pixels with any channel differing by more than `tolerance`
  Image visual;                ///< |a - b| per channel, amplified x4, for humans
};
ImageDiff Compare(const Image& a, const Image& b, int tolerance);

}  // namespace pdw::render
