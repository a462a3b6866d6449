#include "render/layout.h"

#include <cstdio>

#include <algorithm>
#include <cmath>

namespace crawlerlab::render {

std::string format_number(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::vector<Rect> grid_cells(int width, int height, int n, const GridParams& g) {
  std::vector<Rect> cells;
  if (n <= 0) return cells;
  const int cols = std::clamp(g.columns, 1, n);
  const int rows = (n + cols - 1) / cols;
  const float w = std::floor((width - 2 * g.margin - (cols - 1) * g.gap) / cols);
  const float h = std::floor((height - g.header - g.footer - 2 * g.margin - (rows - 1) * g.gap) / rows);
  for (int i = 0; i < n; ++i) {
    const int r = i / cols, c = i % cols;
    cells.push_back({std::floor(g.margin + c * (w + g.gap)), std::floor(g.header + g.margin + r * (h + g.gap)), w, h});
  }
  return cells;
}

double nice_tick(double span, int count) {
  if (span <= 0 || count < 1) return 1;
  const double raw = span / count, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

}  // namespace crawlerlab::render
