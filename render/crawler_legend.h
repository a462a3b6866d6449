// The colour key of crawler pictures (a video's footer, a strip's header): what the colours
// of suckers and springs and the marks mean, in as many centred rows as the width needs.
#pragma once

#include "render/colors.h"
#include "render/draw2d.h"
#include "render/theme.h"

namespace crawlerlab::render {

// Which entries the key shows, and how large.
struct CrawlerLegend {
  Palette palette;
  bool failing = false;     // a failing sucker (framed and crossed out; its strip cells)
  bool head_line = false;   // a strip's line at the head's first position
  float text_size = 0;      // 0: the theme's label size
  Theme theme;
};

// Returns the height the key takes across `width` pixels.
float crawler_legend_height(const Draw2D& d, float width, const CrawlerLegend& l);

// Draws the key in `area`, its rows centred.
void draw_crawler_legend(Draw2D& d, const Rect& area, const CrawlerLegend& l);

}  // namespace crawlerlab::render
