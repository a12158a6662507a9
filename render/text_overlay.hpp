#pragma once
// Text on pictures, drawn on the CPU with FreeType after the frame is read back (top row first), so
// the overlay never depends on the GL state. The default face is DejaVu Sans from Debian's
// fonts-dejavu-core, located at configure time.

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "render/image.hpp"

namespace pdw::render {

/// One font face at one pixel size, with its rendered glyphs cached. Owns the FreeType library and
/// face; not thread-safe.
class Font {
 public:
  /// `path` empty means the configured default (DejaVuSans.ttf). Throws std::runtime_error if the
  /// face cannot be loaded. `pixel_height` is the em size (unit: px).
  explicit Font(int pixel_height, const std::string& path = "");
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Draws UTF-8 `text` with its top-left corner at (x, y), in `rgb`. Returns the pen advance (px).
  int Draw(Image& img, int x, int y, const std::string& text, const std::uint8_t rgb[3]);
  /// Width of `text` in pixels.
  int Measure(const std::string& text);
  /// Distance between baselines (unit: px).
  int line_height() const { return line_height_; }

  /// The default font file, as found at configure time.
  static std::string DefaultPath();

 private:
  struct Glyph {
    int left = 0, top = 0, advance = 0, width = 0, rows = 0;
    std::vector<std::uint8_t> coverage;
  };
  const Glyph& GlyphFor(char32_t code);
  struct Library;
  std::unique_ptr<Library> ft_;
  int ascender_ = 0, line_height_ = 0;
  std::map<char32_t, Glyph> cache_;
};

/// Draws `lines` in a translucent dark panel at the top-left corner of `img` (white text), or at
/// the bottom-left corner if `bottom`.
void DrawPanel(Image& img, Font& font, const std::vector<std::string>& lines, bool bottom = false);

}  // namespace pdw::render
