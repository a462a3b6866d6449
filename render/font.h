// Text from assets/fonts/DejaVuSans.ttf, rasterised at many pixel sizes into one alpha atlas
// by ImGui's font atlas (stb_truetype inside libimgui). No ImGui context is needed. Text of a
// size between two baked sizes is drawn from the larger one with its quads scaled, so every
// size is drawn at the size asked (pictures scale with their frame, render/theme.h).
#pragma once

#include <memory>
#include <string_view>
#include <vector>

struct ImFontAtlas;
struct ImFont;

namespace crawlerlab::render {

// Sizes (pixel heights) baked into the atlas: every pixel to 16, then steps of about a tenth
// (21, 30 and 36 are the caption and title of a 1920x1080 frame). Above the largest, text is
// the largest scaled up.
struct FontParams {
  std::vector<float> sizes = {6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 18, 20, 21, 22, 24, 27, 30, 33, 36, 40, 44, 48, 56, 64};
};

// Where text of one size comes from: a baked size and the factor its glyph quads are scaled
// by (exactly 1 when a baked size is within half a pixel: such text stays pixel-sharp).
struct FontPick {
  int index = 0;
  float scale = 1;
};

// One glyph's quad relative to the pen (top of the line), and its atlas coordinates.
struct Glyph {
  float x0, y0, x1, y1;
  float u0, v0, u1, v1;
  float advance;
};

class Font {
 public:
  // Rasterises the embedded font at every size of `params` (CPU only; no GL needed).
  explicit Font(const FontParams& params = {});
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // The alpha atlas (one byte per texel).
  const unsigned char* atlas_pixels() const { return pixels_; }
  int atlas_width() const { return width_; }
  int atlas_height() const { return height_; }
  // Atlas coordinates of a fully opaque texel (solid shapes use it).
  float white_u() const { return white_u_; }
  float white_v() const { return white_v_; }

  // Returns how text of `pixels` is drawn: the baked size within half a pixel, else the next
  // larger one (the largest, for text larger than every baked size) scaled to `pixels`.
  FontPick pick(float pixels) const;
  // Returns the baked pixel size at `index`.
  float size_at(int index) const;
  // Returns the glyph of `codepoint` at size `index` ('?' when missing).
  Glyph glyph(unsigned codepoint, int index) const;
  // Returns the width in pixels of UTF-8 `text` at size `index`.
  float text_width(std::string_view text, int index) const;
  // Returns the distance from the top of the line to the baseline at size `index`.
  float ascent(int index) const;

 private:
  std::unique_ptr<ImFontAtlas> atlas_;
  std::vector<ImFont*> fonts_;
  std::vector<unsigned char> ttf_;  // the atlas reads the font while building
  unsigned char* pixels_ = nullptr;
  int width_ = 0, height_ = 0;
  float white_u_ = 0, white_v_ = 0;
};

// Decodes one UTF-8 code point from `s` at `i` and advances `i` (invalid bytes give U+FFFD).
unsigned next_codepoint(std::string_view s, std::size_t& i);

}  // namespace crawlerlab::render
