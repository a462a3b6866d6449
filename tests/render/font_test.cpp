// The font's atlas: the one the build bakes is, byte for byte, the one rasterising the font
// gives (so text looks the same either way); its bytes read back whole and short ones are
// refused; sizes the build did not bake are rasterised; missing glyphs fall back to '?'.
#include <gtest/gtest.h>

#include <string>

#include "render/assets.h"
#include "render/font.h"

namespace crawlerlab::render {
namespace {

TEST(FontAtlas, BakedAtlasIsTheRasterisedOne) {
  const Font font;
  ASSERT_TRUE(font.baked()) << "the build linked in no baked atlas of the default sizes";
  const FontAtlas rasterised = build_font_atlas({}, font_ttf());
  ASSERT_EQ(font.atlas().sizes.size(), rasterised.sizes.size());
  for (std::size_t k = 0; k < rasterised.sizes.size(); ++k) {
    SCOPED_TRACE("size " + std::to_string(rasterised.sizes[k].pixels));
    EXPECT_EQ(font.atlas().sizes[k], rasterised.sizes[k]);
  }
  EXPECT_EQ(font.atlas_width(), rasterised.width);
  EXPECT_EQ(font.atlas_height(), rasterised.height);
  EXPECT_EQ(font.white_u(), rasterised.white_u);
  EXPECT_EQ(font.white_v(), rasterised.white_v);
  EXPECT_TRUE(font.atlas().pixels == rasterised.pixels) << "the atlas textures differ";
}

TEST(FontAtlas, BytesReadBackWholeAndShortOnesAreRefused) {
  const FontAtlas a = build_font_atlas(FontParams{{9, 17}}, font_ttf());
  const std::string bytes = encode_font_atlas(a);
  FontAtlas b;
  ASSERT_TRUE(decode_font_atlas(bytes, b));
  EXPECT_EQ(a, b);
  FontAtlas untouched;
  for (std::size_t cut : {std::size_t{0}, std::size_t{7}, std::size_t{40}, bytes.size() / 2, bytes.size() - 1}) {
    EXPECT_FALSE(decode_font_atlas(std::string_view(bytes).substr(0, cut), untouched)) << cut << " bytes";
  }
  EXPECT_FALSE(decode_font_atlas(bytes + "x", untouched));
  std::string other = bytes;
  other[6] = '9';  // another format
  EXPECT_FALSE(decode_font_atlas(other, untouched));
  EXPECT_TRUE(untouched.sizes.empty() && untouched.pixels.empty());
}

TEST(Font, SizesNotBakedAreRasterised) {
  const Font font(FontParams{{12, 30}});
  EXPECT_FALSE(font.baked());
  ASSERT_EQ(font.atlas().sizes.size(), 2u);
  EXPECT_EQ(font.size_at(1), 30.0f);
  EXPECT_EQ(font.pick(29.8f).index, 1);
  // The same glyph shapes as the baked 12 and 30 (their places in the atlas differ).
  const Font baked;
  const int b12 = baked.pick(12).index, b30 = baked.pick(30).index;
  for (unsigned cp : {unsigned{'A'}, unsigned{'g'}, 0x3BAu}) {
    const Glyph g = font.glyph(cp, 0), h = baked.glyph(cp, b12);
    EXPECT_EQ(g.x0, h.x0);
    EXPECT_EQ(g.x1, h.x1);
    EXPECT_EQ(g.advance, h.advance);
    EXPECT_EQ(font.glyph(cp, 1).advance, baked.glyph(cp, b30).advance);
  }
}

TEST(Font, MissingGlyphsAreTheQuestionMark) {
  const Font font;
  const int k = font.pick(14).index;
  const Glyph q = font.glyph('?', k);
  EXPECT_GT(q.advance, 0);
  for (unsigned cp : {0x4E00u, 0x1F600u, 0x25D0u}) EXPECT_EQ(font.glyph(cp, k), q) << std::hex << cp;
  EXPECT_NE(font.glyph('A', k), q);
  EXPECT_EQ(font.text_width("A?", k), font.glyph('A', k).advance + q.advance);
}

}  // namespace
}  // namespace crawlerlab::render
