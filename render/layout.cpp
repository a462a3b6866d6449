#include "render/layout.h"

#include <cstdio>

#include <algorithm>
#include <cmath>
#include <utility>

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

std::vector<Rect> uncovered(int width, int height, const std::vector<Rect>& covered) {
  // Cut the frame into bands at every rectangle's top and bottom; in each band the gaps between
  // the covering rectangles are the uncovered part. A band whose gaps repeat the band above
  // extends that band's rectangles instead of adding new ones.
  std::vector<float> edges = {0, static_cast<float>(height)};
  for (const Rect& r : covered) edges.push_back(r.y), edges.push_back(r.bottom());
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<Rect> out, previous;
  for (std::size_t i = 0; i + 1 < edges.size(); ++i) {
    const float y0 = std::max(edges[i], 0.0f), y1 = std::min(edges[i + 1], static_cast<float>(height));
    if (y1 <= y0) continue;
    std::vector<std::pair<float, float>> spans;
    for (const Rect& r : covered)
      if (r.y <= y0 && r.bottom() >= y1 && r.w > 0) spans.emplace_back(r.x, r.right());
    std::sort(spans.begin(), spans.end());
    std::vector<Rect> gaps;
    float x = 0;
    for (const auto& [a, b] : spans) {
      if (a > x) gaps.push_back({x, y0, std::min(a, static_cast<float>(width)) - x, y1 - y0});
      x = std::max(x, b);
      if (x >= width) break;
    }
    if (x < width) gaps.push_back({x, y0, width - x, y1 - y0});
    const bool same = gaps.size() == previous.size() &&
                      std::equal(gaps.begin(), gaps.end(), previous.begin(), [&](const Rect& g, const Rect& p) {
                        return g.x == p.x && g.w == p.w && p.bottom() == y0;
                      });
    if (same) {
      for (std::size_t k = out.size() - gaps.size(); k < out.size(); ++k) out[k].h += y1 - y0;
      for (Rect& p : previous) p.h += y1 - y0;
    } else {
      out.insert(out.end(), gaps.begin(), gaps.end());
      previous = gaps;
    }
  }
  return out;
}

double nice_tick(double span, int count) {
  if (span <= 0 || count < 1) return 1;
  const double raw = span / count, mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double f = raw / mag;
  return (f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10) * mag;
}

}  // namespace crawlerlab::render

namespace crawlerlab::render {

std::vector<std::string> wrap_text(const Draw2D& d, const std::string& text, float size, float width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t j = std::min(text.find(' ', i), text.size());
    const std::string word = text.substr(i, j - i);
    const std::string longer = line.empty() ? word : line + " " + word;
    if (!line.empty() && d.text_width(longer, size) > width) {
      lines.push_back(line);
      line = word;
    } else {
      line = longer;
    }
    i = j + 1;
  }
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

double nice_step_at_least(double least) {
  if (!(least > 0) || !std::isfinite(least)) return 1;
  double mag = std::pow(10.0, std::floor(std::log10(least)));
  for (;; mag *= 10)
    for (double m : {1.0, 2.0, 5.0})
      if (m * mag >= least * (1 - 1e-12)) return m * mag;
}

}  // namespace crawlerlab::render
