#include "render/text_overlay.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <stdexcept>

namespace pdw::render {

struct Font::Library {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~Library() {
    if (face) FT_Done_Face(face);
    if (library) FT_Done_FreeType(library);
  }
};

namespace {

// Decodes UTF-8; malformed bytes come out as U+FFFD.
std::vector<char32_t> Decode(const std::string& s) {
  std::vector<char32_t> out;
  for (std::size_t i = 0; i < s.size();) {
    const auto c = static_cast<unsigned char>(s[i]);
    int len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : (c >> 3) == 30 ? 4 : 0;
    if (len == 0 || i + len > s.size()) {
      out.push_back(0xFFFD);
      ++i;
      continue;
    }
    char32_t cp = len == 1 ? c : c & (0x7F >> len);
    for (int k = 1; k < len; ++k) cp = (cp << 6) | (static_cast<unsigned char>(s[i + k]) & 0x3F);
    out.push_back(cp);
    i += len;
  }
  return out;
}

}  // namespace

std::string Font::DefaultPath() { return PDW_FONT_FILE; }

Font::Font(int pixel_height, const std::string& path) : ft_(std::make_unique<Library>()) {
  const std::string file = path.empty() ? DefaultPath() : path;
  if (FT_Init_FreeType(&ft_->library) != 0) throw std::runtime_error("FreeType: cannot initialise");
  if (FT_New_Face(ft_->library, file.c_str(), 0, &ft_->face) != 0) {
    throw std::runtime_error("FreeType: cannot load the font " + file);
  }
  FT_Set_Pixel_Sizes(ft_->face, 0, static_cast<FT_UInt>(std::max(4, pixel_height)));
  ascender_ = static_cast<int>(ft_->face->size->metrics.ascender >> 6);
  line_height_ = static_cast<int>(ft_->face->size->metrics.height >> 6);
}

Font::~Font() = default;

const Font::Glyph& Font::GlyphFor(char32_t code) {
  auto it = cache_.find(code);
  if (it != cache_.end()) return it->second;
  Glyph g;
  if (FT_Load_Char(ft_->face, code, FT_LOAD_RENDER) == 0) {
    const FT_GlyphSlot slot = ft_->face->glyph;
    g.left = slot->bitmap_left;
    g.top = slot->bitmap_top;
    g.advance = static_cast<int>(slot->advance.x >> 6);
    g.width = static_cast<int>(slot->bitmap.width);
    g.rows = static_cast<int>(slot->bitmap.rows);
    g.coverage.resize(std::size_t(g.width) * g.rows);
    for (int r = 0; r < g.rows; ++r) {
      std::copy_n(slot->bitmap.buffer + r * slot->bitmap.pitch, g.width, &g.coverage[std::size_t(r) * g.width]);
    }
  }
  return cache_.emplace(code, std::move(g)).first->second;
}

int Font::Measure(const std::string& text) {
  int w = 0;
  for (char32_t c : Decode(text)) w += GlyphFor(c).advance;
  return w;
}

int Font::Draw(Image& img, int x, int y, const std::string& text, const std::uint8_t rgb[3]) {
  int pen = x;
  const int baseline = y + ascender_;
  for (char32_t c : Decode(text)) {
    const Glyph& g = GlyphFor(c);
    for (int r = 0; r < g.rows; ++r) {
      const int py = baseline - g.top + r;
      if (py < 0 || py >= img.height) continue;
      for (int col = 0; col < g.width; ++col) {
        const int px = pen + g.left + col;
        if (px < 0 || px >= img.width) continue;
        const int a = g.coverage[std::size_t(r) * g.width + col];
        if (a == 0) continue;
        std::uint8_t* p = img.At(px, py);
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>((p[k] * (255 - a) + rgb[k] * a + 127) / 255);
      }
    }
    pen += g.advance;
  }
  return pen - x;
}

void DrawPanel(Image& img, Font& font, const std::vector<std::string>& lines, bool bottom) {
  if (lines.empty()) return;
  const int pad = std::max(3, font.line_height() / 3);
  int w = 0;
  for (const auto& l : lines) w = std::max(w, font.Measure(l));
  const std::uint8_t dark[3] = {16, 20, 28}, white[3] = {255, 255, 255};
  const int h = int(lines.size()) * font.line_height() + 2 * pad;
  const int top = bottom ? img.height - pad - h : pad;
  FillRect(img, pad, top, w + 2 * pad, h, dark, 0.55);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    font.Draw(img, 2 * pad, top + pad + int(i) * font.line_height(), lines[i], white);
  }
}

}  // namespace pdw::render
