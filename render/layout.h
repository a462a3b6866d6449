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

// Splits `text` at spaces into lines no wider than `width` at `size` (a word wider than the
// width gets a line of its own).
std::vector<std::string> wrap_text(const Draw2D& d, const std::string& text, float size, float width);

// Returns a "nice" tick spacing (1, 2 or 5 times a power of ten) giving about `count` ticks over `span`.
double nice_tick(double span, int count);
// Returns the smallest "nice" step (1, 2 or 5 times a power of ten) of at least `least`: ticks
// that many pixels apart never come closer.
double nice_step_at_least(double least);

}  // namespace crawlerlab::render
