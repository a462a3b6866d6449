// Placing panels in a frame: a title band, a grid of equal cells, a footer band.
#pragma once

#include <string>
#include <vector>

#include "render/draw2d.h"

namespace crawlerlab::render {

// Bands and gaps of a frame layout, in pixels.
struct GridParams {
  int columns = 1;
  float header = 0, footer = 0;
  float margin = 12, gap = 10;
};

// Returns `n` cells of equal size filling width x height below the header and above the footer,
// row by row; coordinates are whole pixels.
std::vector<Rect> grid_cells(int width, int height, int n, const GridParams& g);

// Returns rectangles of whole pixels that tile the part of the width x height frame no rectangle
// of `covered` covers (bands top to bottom; `covered` in whole pixels).
std::vector<Rect> uncovered(int width, int height, const std::vector<Rect>& covered);

// Returns `v` formatted with the printf format `fmt` (one double), for labels and read-outs.
std::string format_number(const char* fmt, double v);

// Returns a "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `count` ticks over `span`.
double nice_tick(double span, int count);

}  // namespace crawlerlab::render
