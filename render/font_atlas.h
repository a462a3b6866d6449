// The font's atlas as plain data: every baked size's glyphs and the alpha texture they lie in,
// rasterised by ImGui's font atlas (stb_truetype inside libimgui), and the bytes that carry it
// from the build to the program. Rasterising every size takes longer than the rest of a
// rendering command's start, so the native build bakes the default sizes once
// (render/font_bake.cpp) and links the bytes in; render/font.h reads them, and rasterises only
// sizes it was not built with.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace crawlerlab::render {

// Sizes (pixel heights) baked into the atlas: every pixel to 16, then steps of about a tenth
// (21, 30 and 36 are the caption and title of a 1920x1080 frame). Above the largest, text is
// the largest scaled up.
struct FontParams {
  std::vector<float> sizes = {6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 18, 20, 21, 22, 24, 27, 30, 33, 36, 40, 44, 48, 56, 64};
};

// One glyph's quad relative to the pen (top of the line), and its atlas coordinates.
struct Glyph {
  float x0, y0, x1, y1;
  float u0, v0, u1, v1;
  float advance;
  bool operator==(const Glyph&) const = default;
};

struct FontAtlas {
  // One baked size: its glyphs in ImGui's order, and the one a missing code point gets.
  struct Size {
    float pixels = 0, ascent = 0;
    std::vector<unsigned> codepoints;  // of glyphs[i]
    std::vector<Glyph> glyphs;
    int fallback = -1;  // index into glyphs, or -1
    bool operator==(const Size&) const = default;
  };
  std::vector<Size> sizes;
  int width = 0, height = 0;
  float white_u = 0, white_v = 0;  // a fully opaque texel
  std::vector<unsigned char> pixels;  // width x height alpha bytes, row by row
  bool operator==(const FontAtlas&) const = default;
};

// Rasterises the TrueType font `ttf` at every size of `params` into one atlas, as ImGui builds
// it; throws std::runtime_error when the font cannot be read.
FontAtlas build_font_atlas(const FontParams& params, std::string_view ttf);
// The atlas as bytes (host byte order: built and read on one machine).
std::string encode_font_atlas(const FontAtlas& atlas);
// Reads encode_font_atlas's bytes; false (and `out` untouched) when they are not such bytes.
bool decode_font_atlas(std::string_view bytes, FontAtlas& out);

}  // namespace crawlerlab::render
