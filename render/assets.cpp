#include "render/assets.h"

// Symbols defined by embedded_assets.S (generated from embedded_assets.S.in).
extern "C" {
extern const char crawlerlab_asset_draw2d_vert[], crawlerlab_asset_draw2d_vert_end[];
extern const char crawlerlab_asset_draw2d_frag[], crawlerlab_asset_draw2d_frag_end[];
extern const char crawlerlab_asset_font[], crawlerlab_asset_font_end[];
extern const char crawlerlab_asset_font_atlas[], crawlerlab_asset_font_atlas_end[];
}

namespace crawlerlab::render {

namespace {
std::string_view span_of(const char* begin, const char* end) {
  return {begin, static_cast<std::size_t>(end - begin)};
}
}  // namespace

std::string_view draw2d_vertex_shader() { return span_of(crawlerlab_asset_draw2d_vert, crawlerlab_asset_draw2d_vert_end); }
std::string_view draw2d_fragment_shader() { return span_of(crawlerlab_asset_draw2d_frag, crawlerlab_asset_draw2d_frag_end); }
std::string_view font_ttf() { return span_of(crawlerlab_asset_font, crawlerlab_asset_font_end); }
std::string_view baked_font_atlas() { return span_of(crawlerlab_asset_font_atlas, crawlerlab_asset_font_atlas_end); }

}  // namespace crawlerlab::render
