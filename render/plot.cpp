#include "render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/render_target.h"

namespace crawlerlab::render {

namespace {

constexpr float kTitleSize = 20, kLabelSize = 16, kTickSize = 14;

struct Range {
  double lo = INFINITY, hi = -INFINITY;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  // Pads a data range by 5% each side (and widens a flat one) so markers stay inside the axes.
  void pad() {
    if (!(lo <= hi)) lo = 0, hi = 1;
    if (hi - lo < 1e-300) {
      const double w = std::max(std::abs(lo) * 0.1, 1e-9);
      lo -= w;
      hi += w;
    }
    const double m = 0.05 * (hi - lo);
    lo -= m;
    hi += m;
  }
};

void dashed_line(Draw2D& d, float x0, float y0, float x1, float y1, float width, Color c) {
  const float len = std::hypot(x1 - x0, y1 - y0);
  if (len <= 0) return;
  const float dash = 8, gap = 5;
  for (float s = 0; s < len; s += dash + gap) {
    const float e = std::min(len, s + dash);
    d.line(x0 + (x1 - x0) * s / len, y0 + (y1 - y0) * s / len, x0 + (x1 - x0) * e / len, y0 + (y1 - y0) * e / len,
           width, c);
  }
}

}  // namespace

Color series_color(int index) {
  // Okabe-Ito, without yellow (poor on white).
  static const Color colors[] = {rgb(0x0072b2), rgb(0xd55e00), rgb(0x009e73), rgb(0xcc79a7),
                                 rgb(0xe69f00), rgb(0x56b4e9), rgb(0x000000)};
  return colors[static_cast<size_t>(index) % (sizeof colors / sizeof colors[0])];
}

Color sequential_color(double t) {
  t = std::clamp(std::isfinite(t) ? t : 0.0, 0.0, 1.0);
  // Light yellow-green to dark blue (a perceptually ordered ramp, like viridis reversed in lightness).
  static const Color stops[] = {rgb(0xffffd9), rgb(0xc7e9b4), rgb(0x7fcdbb), rgb(0x41b6c4),
                                rgb(0x1d91c0), rgb(0x225ea8), rgb(0x0c2c84)};
  const double s = t * 6.0;
  const int i = std::min(5, static_cast<int>(s));
  return mix(stops[i], stops[i + 1], s - i);
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) return ticks;
  const double raw = (hi - lo) / std::max(1, target);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double step = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw) {
      step = m * mag;
      break;
    }
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * step; v += step)
    ticks.push_back(std::abs(v) < 1e-12 * step ? 0.0 : v);
  return ticks;
}

std::string tick_label(double value, double step) {
  char buf[32];
  const double a = std::abs(step);
  if (a >= 1e5 || (a < 1e-3 && a > 0)) std::snprintf(buf, sizeof buf, "%.2g", value);
  else {
    const int decimals = a >= 1 ? 0 : static_cast<int>(std::ceil(-std::log10(a) - 1e-9));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
  }
  return buf;
}

namespace {

// Draws title, axes box, grid, ticks and labels; returns the plotting area's frame.
PlotFrame draw_axes(Draw2D& d, const Rect& b, const std::string& title, const std::string& xl, const std::string& yl,
                    double x0, double x1, double y0, double y1, const Palette& pal, float right_margin = 20,
                    const std::vector<std::string>* x_names = nullptr, const std::vector<std::string>* y_names = nullptr) {
  const float top = b.y + (title.empty() ? 12.f : 40.f) + (yl.empty() ? 0.f : 22.f);
  float left = 70;
  if (y_names)
    for (auto& s : *y_names) left = std::max(left, d.text_width(s, kTickSize) + 16);
  PlotFrame f;
  f.area = {b.x + left, top, b.w - left - right_margin, b.bottom() - 56 - top};
  f.x_min = x0, f.x_max = x1, f.y_min = y0, f.y_max = y1;
  if (!title.empty()) d.text(b.x + b.w / 2, b.y + 10, title, kTitleSize, pal.text, Align::center);
  if (!yl.empty()) d.text(f.area.x, top - 22, yl, kLabelSize, pal.text);
  if (!xl.empty()) d.text(f.area.x + f.area.w / 2, f.area.bottom() + 30, xl, kLabelSize, pal.text, Align::center);
  d.rect(f.area, pal.background);
  if (!x_names) {
    const auto xt = nice_ticks(x0, x1);
    const double step = xt.size() > 1 ? xt[1] - xt[0] : 1;
    for (double v : xt) {
      const float x = std::round(f.px(v));
      d.line(x, f.area.y, x, f.area.bottom(), 1, pal.grid);
      d.line(x, f.area.bottom(), x, f.area.bottom() + 5, 1, pal.text);
      d.text(x, f.area.bottom() + 7, tick_label(v, step), kTickSize, pal.text, Align::center);
    }
  }
  if (!y_names) {
    const auto yt = nice_ticks(y0, y1);
    const double step = yt.size() > 1 ? yt[1] - yt[0] : 1;
    for (double v : yt) {
      const float y = std::round(f.py(v));
      d.line(f.area.x, y, f.area.right(), y, 1, pal.grid);
      d.line(f.area.x - 5, y, f.area.x, y, 1, pal.text);
      d.text_centered_y(f.area.x - 8, y, tick_label(v, step), kTickSize, pal.text, Align::right);
    }
  }
  return f;
}

bool dashed_style(SeriesStyle s) { return s == SeriesStyle::dashed || s == SeriesStyle::dashed_markers; }
bool marker_style(SeriesStyle s) {
  return s == SeriesStyle::lines_markers || s == SeriesStyle::markers || s == SeriesStyle::dashed_markers;
}

// How many of the plot's drawn points fall inside `box`: markers, and lines, bars and bands
// sampled every 4 pixels along their length.
int points_hidden(const LinePlot& plot, const PlotFrame& f, const Rect& box) {
  int hidden = 0;
  auto point = [&](float x, float y) {
    hidden += x >= box.x && x <= box.right() && y >= box.y && y <= box.bottom();
  };
  auto segment = [&](double x0, double y0, double x1, double y1) {
    if (!std::isfinite(y0) || !std::isfinite(y1)) return;
    const float px0 = f.px(x0), py0 = f.py(y0), px1 = f.px(x1), py1 = f.py(y1);
    const int steps = std::clamp(static_cast<int>(std::hypot(px1 - px0, py1 - py0) / 4), 1, 10000);
    for (int k = 0; k <= steps; ++k) point(px0 + (px1 - px0) * k / steps, py0 + (py1 - py0) * k / steps);
  };
  for (const auto& b : plot.bands)
    for (size_t i = 1; i < std::min({b.x.size(), b.lo.size(), b.hi.size()}); ++i) {
      segment(b.x[i - 1], b.lo[i - 1], b.x[i], b.lo[i]);
      segment(b.x[i - 1], b.hi[i - 1], b.x[i], b.hi[i]);
    }
  for (const auto& s : plot.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    for (size_t i = 0; i < n; ++i) {
      if (!std::isfinite(s.y[i])) continue;
      if (s.style == SeriesStyle::bars) segment(s.x[i], std::clamp(0.0, f.y_min, f.y_max), s.x[i], s.y[i]);
      else point(f.px(s.x[i]), f.py(s.y[i]));
      const bool lines = s.style != SeriesStyle::bars && s.style != SeriesStyle::markers &&
                         s.style != SeriesStyle::faint_markers;
      if (lines && i > 0) segment(s.x[i - 1], s.y[i - 1], s.x[i], s.y[i]);
    }
  }
  return hidden;
}

// The legend's box (w x h): in the corner of the plotting area where it hides the fewest drawn
// points, top right when several hide equally few.
Rect legend_box(const LinePlot& plot, const PlotFrame& f, float w, float h) {
  const float left = f.area.x + 8, right = f.area.right() - w - 8, top = f.area.y + 8, bottom = f.area.bottom() - h - 8;
  const Rect corners[] = {{right, top, w, h}, {left, top, w, h}, {right, bottom, w, h}, {left, bottom, w, h}};
  Rect best = corners[0];
  int fewest = points_hidden(plot, f, best);
  for (const Rect& c : corners) {
    if (fewest == 0) break;
    const int hidden = points_hidden(plot, f, c);
    if (hidden < fewest) fewest = hidden, best = c;
  }
  return best;
}

}  // namespace

PlotFrame draw_line_plot(Draw2D& d, const Rect& bounds, const LinePlot& plot, const Palette& pal) {
  Range xr, yr;
  bool bars = false;
  for (const auto& b : plot.bands)
    for (size_t i = 0; i < std::min({b.x.size(), b.lo.size(), b.hi.size()}); ++i) {
      xr.add(b.x[i]);
      yr.add(b.lo[i]);
      yr.add(b.hi[i]);
    }
  for (const auto& s : plot.series) {
    for (size_t i = 0; i < s.y.size(); ++i) {
      xr.add(s.x[i]);
      const double e = i < s.err.size() && std::isfinite(s.err[i]) ? s.err[i] : 0.0;
      yr.add(s.y[i] - e);
      yr.add(s.y[i] + e);
    }
    bars |= s.style == SeriesStyle::bars;
  }
  if (bars) yr.add(0.0);
  xr.pad();
  yr.pad();
  PlotFrame f = draw_axes(d, bounds, plot.title, plot.x_label, plot.y_label, plot.x_min.value_or(xr.lo),
                          plot.x_max.value_or(xr.hi), plot.y_min.value_or(yr.lo), plot.y_max.value_or(yr.hi), pal, 20,
                          plot.x_categories.empty() ? nullptr : &plot.x_categories);
  for (size_t c = 0; c < plot.x_categories.size(); ++c) {
    const float x = std::round(f.px(static_cast<double>(c)));
    d.line(x, f.area.bottom(), x, f.area.bottom() + 5, 1, pal.text);
    d.text(x, f.area.bottom() + 7, plot.x_categories[c], kTickSize, pal.text, Align::center);
  }
  d.set_clip(f.area);
  for (const auto& b : plot.bands) {
    const size_t m = std::min({b.x.size(), b.lo.size(), b.hi.size()});
    const Color c = b.color.with_alpha(60);
    for (size_t i = 1; i < m; ++i) {
      if (!std::isfinite(b.lo[i - 1]) || !std::isfinite(b.hi[i - 1]) || !std::isfinite(b.lo[i]) || !std::isfinite(b.hi[i]))
        continue;
      const float x0 = f.px(b.x[i - 1]), x1 = f.px(b.x[i]);
      d.triangle(x0, f.py(b.lo[i - 1]), x1, f.py(b.lo[i]), x1, f.py(b.hi[i]), c);
      d.triangle(x0, f.py(b.lo[i - 1]), x1, f.py(b.hi[i]), x0, f.py(b.hi[i - 1]), c);
    }
  }
  for (const auto& s : plot.series) {
    const size_t n = std::min(s.x.size(), s.y.size());
    if (s.style == SeriesStyle::faint_markers) {
      for (size_t i = 0; i < n; ++i)
        if (std::isfinite(s.y[i])) d.disc(f.px(s.x[i]), f.py(s.y[i]), 3.f, s.color.with_alpha(90));
      continue;
    }
    if (s.style == SeriesStyle::bars) {
      double dx = INFINITY;
      for (size_t i = 1; i < n; ++i) dx = std::min(dx, std::abs(s.x[i] - s.x[i - 1]));
      if (!std::isfinite(dx)) dx = (f.x_max - f.x_min) / 20;
      const float half = std::max(1.f, std::abs(f.px(dx) - f.px(0)) * 0.4f);
      const float base = f.py(std::clamp(0.0, f.y_min, f.y_max));
      for (size_t i = 0; i < n; ++i) {
        const float top = f.py(s.y[i]);
        d.rect({f.px(s.x[i]) - half, std::min(top, base), 2 * half, std::abs(base - top)}, s.color.with_alpha(200));
      }
      continue;
    }
    if (s.style != SeriesStyle::markers)
      for (size_t i = 1; i < n; ++i) {
        if (!std::isfinite(s.y[i - 1]) || !std::isfinite(s.y[i])) continue;
        if (dashed_style(s.style))
          dashed_line(d, f.px(s.x[i - 1]), f.py(s.y[i - 1]), f.px(s.x[i]), f.py(s.y[i]), 2, s.color);
        else
          d.line(f.px(s.x[i - 1]), f.py(s.y[i - 1]), f.px(s.x[i]), f.py(s.y[i]), 2, s.color);
      }
    for (size_t i = 0; i < n && i < s.err.size(); ++i) {
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.err[i]) || s.err[i] <= 0) continue;
      const float x = f.px(s.x[i]), lo = f.py(s.y[i] - s.err[i]), hi = f.py(s.y[i] + s.err[i]);
      d.line(x, lo, x, hi, 1.5f, s.color);
      d.line(x - 4, lo, x + 4, lo, 1.5f, s.color);
      d.line(x - 4, hi, x + 4, hi, 1.5f, s.color);
    }
    if (marker_style(s.style))
      for (size_t i = 0; i < n; ++i)
        if (std::isfinite(s.y[i])) d.disc(f.px(s.x[i]), f.py(s.y[i]), 4.5f, s.color);
  }
  d.clear_clip();
  d.rect_outline(f.area, 1, pal.text);

  if (plot.legend) {
    float w = 0;
    int entries = 0;
    for (const auto& s : plot.series)
      if (!s.label.empty()) {
        w = std::max(w, d.text_width(s.label, kTickSize));
        ++entries;
      }
    if (entries > 0) {
      const float lh = d.line_height(kTickSize) + 4;
      const Rect box = legend_box(plot, f, w + 44, lh * entries + 8);
      f.legend = box;
      d.rect(box, pal.background.with_alpha(230));
      d.rect_outline(box, 1, pal.grid);
      float y = box.y + 4 + lh / 2;
      for (const auto& s : plot.series) {
        if (s.label.empty()) continue;
        const float x = box.x + 8;
        if (s.style == SeriesStyle::bars) d.rect({x + 4, y - 5, 14, 10}, s.color.with_alpha(200));
        else if (s.style == SeriesStyle::faint_markers) d.disc(x + 12, y, 3.f, s.color.with_alpha(90));
        else if (s.style == SeriesStyle::dashed_markers) {
          // Two short dashes either side of the marker: the plot's 8 px dashes would put their
          // only gap under the marker and read as the solid lines_markers swatch.
          d.line(x, y, x + 4, y, 2, s.color);
          d.line(x + 20, y, x + 24, y, 2, s.color);
        } else if (dashed_style(s.style)) dashed_line(d, x, y, x + 24, y, 2, s.color);
        else if (s.style != SeriesStyle::markers) d.line(x, y, x + 24, y, 2, s.color);
        if (marker_style(s.style)) d.disc(x + 12, y, 4.5f, s.color);
        d.text_centered_y(x + 32, y, s.label, kTickSize, pal.text);
        y += lh;
      }
    }
  }
  return f;
}

void draw_heat_map(Draw2D& d, const Rect& bounds, const HeatMap& map, const Palette& pal) {
  Range vr;
  for (double v : map.values) vr.add(v);
  const double lo = map.v_min.value_or(std::isfinite(vr.lo) ? vr.lo : 0.0);
  double hi = map.v_max.value_or(std::isfinite(vr.hi) ? vr.hi : 1.0);
  if (!(hi > lo)) hi = lo + 1;
  const float bar_w = 110;
  const PlotFrame f = draw_axes(d, bounds, map.title, map.x_label, map.y_label, 0, map.cols, 0, map.rows, pal, bar_w,
                                map.col_labels.empty() ? nullptr : &map.col_labels,
                                map.row_labels.empty() ? nullptr : &map.row_labels);
  const float cw = f.area.w / std::max(1, map.cols), ch = f.area.h / std::max(1, map.rows);
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.cols; ++c) {
      const double v = map.values[static_cast<size_t>(r) * map.cols + c];
      const Rect cell{f.area.x + c * cw, f.area.y + r * ch, cw, ch};
      if (std::isnan(v)) {
        d.rect(cell, pal.grid);
        d.line(cell.x, cell.bottom(), cell.right(), cell.y, 1, pal.muted_text.with_alpha(120));
      } else {
        d.rect(cell, sequential_color((v - lo) / (hi - lo)));
      }
    }
  for (size_t c = 0; c < map.col_labels.size(); ++c)
    d.text(f.area.x + (c + 0.5f) * cw, f.area.bottom() + 7, map.col_labels[c], kTickSize, pal.text, Align::center);
  for (size_t r = 0; r < map.row_labels.size(); ++r)
    d.text_centered_y(f.area.x - 8, f.area.y + (r + 0.5f) * ch, map.row_labels[r], kTickSize, pal.text, Align::right);
  d.rect_outline(f.area, 1, pal.text);

  // Colour bar: a vertical ramp with ticks.
  const Rect bar{f.area.right() + 24, f.area.y, 18, f.area.h};
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    const float y0 = bar.bottom() - bar.h * (i + 1) / steps, y1 = bar.bottom() - bar.h * i / steps;
    d.rect({bar.x, std::floor(y0), bar.w, std::ceil(y1) - std::floor(y0)}, sequential_color((i + 0.5) / steps));
  }
  d.rect_outline(bar, 1, pal.text);
  const auto ticks = nice_ticks(lo, hi, 5);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  for (double v : ticks) {
    const float y = std::round(bar.bottom() - static_cast<float>((v - lo) / (hi - lo)) * bar.h);
    d.line(bar.right(), y, bar.right() + 4, y, 1, pal.text);
    d.text_centered_y(bar.right() + 7, y, tick_label(v, step), kTickSize, pal.text);
  }
  if (!map.colorbar_label.empty()) d.text(bar.x, bar.y - 22, map.colorbar_label, kTickSize, pal.text);
}

Image render_line_plot(Draw2D& d, const LinePlot& plot, int width, int height) {
  RenderTarget rt(width, height);
  rt.bind();
  const Palette pal;
  d.begin(width, height, pal.background);
  draw_line_plot(d, {0, 0, static_cast<float>(width), static_cast<float>(height)}, plot, pal);
  d.end();
  return rt.read_top_down();
}

Image render_heat_map(Draw2D& d, const HeatMap& map, int width, int height) {
  RenderTarget rt(width, height);
  rt.bind();
  const Palette pal;
  d.begin(width, height, pal.background);
  draw_heat_map(d, {0, 0, static_cast<float>(width), static_cast<float>(height)}, map, pal);
  d.end();
  return rt.read_top_down();
}

}  // namespace crawlerlab::render
