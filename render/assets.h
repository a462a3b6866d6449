// The files of assets/ that the renderer needs, and what the build makes of them, linked into
// the library at build time.
#pragma once

#include <string_view>

namespace crawlerlab::render {

// Source of assets/shaders/draw2d.vert.
std::string_view draw2d_vertex_shader();
// Source of assets/shaders/draw2d.frag.
std::string_view draw2d_fragment_shader();
// Bytes of assets/fonts/DejaVuSans.ttf (licence in assets/fonts/LICENSE-DejaVu.txt).
std::string_view font_ttf();
// The atlas of the font at the default sizes, as render/font_bake.cpp wrote it at build time
// (encode_font_atlas); empty where the build bakes none (the browser's).
std::string_view baked_font_atlas();

}  // namespace crawlerlab::render
