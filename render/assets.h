// The files of assets/ that the renderer needs, linked into the library at build time.
#pragma once

#include <string_view>

namespace crawlerlab::render {

// Source of assets/shaders/draw2d.vert.
std::string_view draw2d_vertex_shader();
// Source of assets/shaders/draw2d.frag.
std::string_view draw2d_fragment_shader();
// Bytes of assets/fonts/DejaVuSans.ttf (licence in assets/fonts/LICENSE-DejaVu.txt).
std::string_view font_ttf();

}  // namespace crawlerlab::render
