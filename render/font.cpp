#include "render/font.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "render/assets.h"

namespace crawlerlab::render {

unsigned next_codepoint(std::string_view s, std::size_t& i) {
  const auto b = static_cast<unsigned char>(s[i++]);
  if (b < 0x80) return b;
  int extra = b >= 0xF0 ? 3 : b >= 0xE0 ? 2 : b >= 0xC0 ? 1 : -1;
  if (extra < 0) return 0xFFFD;
  unsigned cp = b & (0x3F >> extra);
  for (int k = 0; k < extra; ++k) {
    if (i >= s.size() || (static_cast<unsigned char>(s[i]) & 0xC0) != 0x80) return 0xFFFD;
    cp = (cp << 6) | (static_cast<unsigned char>(s[i++]) & 0x3F);
  }
  return cp;
}

Font::Font(const FontParams& params) {
  // The baked atlas when it holds exactly the sizes asked for (its glyphs are the bytes
  // rasterising gives: FontAtlas.BakedAtlasIsTheRasterisedOne).
  FontAtlas baked;
  const auto same_sizes = [&] {
    return std::equal(baked.sizes.begin(), baked.sizes.end(), params.sizes.begin(), params.sizes.end(),
                      [](const FontAtlas::Size& s, float p) { return s.pixels == p; });
  };
  if (decode_font_atlas(baked_font_atlas(), baked) && same_sizes()) {
    atlas_ = std::move(baked);
    baked_ = true;
  } else {
    atlas_ = build_font_atlas(params, font_ttf());
  }
  for (const FontAtlas::Size& s : atlas_.sizes) {
    std::vector<std::int16_t>& index = lookup_.emplace_back();
    for (std::size_t i = 0; i < s.glyphs.size(); ++i) {
      const unsigned cp = s.codepoints[i];
      if (cp >= index.size()) index.resize(cp + 1, -1);
      index[cp] = static_cast<std::int16_t>(i);  // a code point given twice keeps its last glyph
    }
  }
}

Font::~Font() = default;

FontPick Font::pick(float pixels) const {
  const auto& sizes = atlas_.sizes;
  if (!(pixels > 0) || sizes.empty()) return {};
  int nearest = 0, larger = -1, largest = 0;
  for (int i = 0; i < static_cast<int>(sizes.size()); ++i) {
    const float s = sizes[i].pixels;
    if (std::abs(s - pixels) < std::abs(sizes[nearest].pixels - pixels)) nearest = i;
    if (s >= pixels && (larger < 0 || s < sizes[larger].pixels)) larger = i;
    if (s > sizes[largest].pixels) largest = i;
  }
  if (std::abs(sizes[nearest].pixels - pixels) <= 0.5f) return {nearest, 1.0f};
  const int from = larger >= 0 ? larger : largest;
  return {from, pixels / sizes[from].pixels};
}

float Font::size_at(int index) const { return atlas_.sizes[static_cast<std::size_t>(index)].pixels; }

float Font::ascent(int index) const { return atlas_.sizes[static_cast<std::size_t>(index)].ascent; }

Glyph Font::glyph(unsigned codepoint, int index) const {
  // As ImFont::FindGlyph: the code point's glyph, else the size's fallback, else '?'.
  const FontAtlas::Size& s = atlas_.sizes[static_cast<std::size_t>(index)];
  const std::vector<std::int16_t>& lookup = lookup_[static_cast<std::size_t>(index)];
  const auto find = [&](unsigned cp) { return cp < lookup.size() ? static_cast<int>(lookup[cp]) : -1; };
  int g = find(codepoint);
  if (g < 0) g = s.fallback;
  if (g < 0) g = find('?');
  return g < 0 ? Glyph{} : s.glyphs[static_cast<std::size_t>(g)];
}

float Font::text_width(std::string_view text, int index) const {
  float w = 0;
  for (std::size_t i = 0; i < text.size();) w += glyph(next_codepoint(text, i), index).advance;
  return w;
}

}  // namespace crawlerlab::render
