// Text from assets/fonts/DejaVuSans.ttf at many pixel sizes, from one alpha atlas
// (render/font_atlas.h; no ImGui context is needed). Text of a size between two baked sizes is
// drawn from the larger one with its quads scaled, so every size is drawn at the size asked
// (pictures scale with their frame, render/theme.h).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "render/font_atlas.h"

namespace crawlerlab::render {

// Where text of one size comes from: a baked size and the factor its glyph quads are scaled
// by (exactly 1 when a baked size is within half a pixel: such text stays pixel-sharp).
struct FontPick {
  int index = 0;
  float scale = 1;
};

class Font {
 public:
  // The embedded font at every size of `params` (CPU only; no GL needed): the atlas the
  // build baked for the default sizes where there is one, else rasterised now.
  explicit Font(const FontParams& params = {});
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  // The alpha atlas (one byte per texel).
  const unsigned char* atlas_pixels() const { return atlas_.pixels.data(); }
  int atlas_width() const { return atlas_.width; }
  int atlas_height() const { return atlas_.height; }
  // Atlas coordinates of a fully opaque texel (solid shapes use it).
  float white_u() const { return atlas_.white_u; }
  float white_v() const { return atlas_.white_v; }
  // Whether the atlas is the one the build baked (rather than rasterised at construction).
  bool baked() const { return baked_; }
  // The atlas itself.
  const FontAtlas& atlas() const { return atlas_; }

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
  FontAtlas atlas_;
  bool baked_ = false;
  // Per size, the index into its glyphs of each code point up to the largest, -1 for none.
  std::vector<std::vector<std::int16_t>> lookup_;
};

// Decodes one UTF-8 code point from `s` at `i` and advances `i` (invalid bytes give U+FFFD).
unsigned next_codepoint(std::string_view s, std::size_t& i);

}  // namespace crawlerlab::render
