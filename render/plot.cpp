#include "render/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "render/layout.h"
#include "render/render_target.h"

namespace crawlerlab::render {

namespace {

// Text sizes of a plot 720 pixels high (render/theme.h); a 560-pixel figure gets 20, 16 and 14.
constexpr float kTitleSize = 26, kLabelSize = 20, kTickSize = 18;

// A plot's sizes: text and lengths of the theme of its height.
struct Style {
  Theme theme;
  float title, label, tick, u;
};

Style style_of(const Rect& b, float font_scale) {
  const Theme t = Theme::for_height(b.h, font_scale);
  return {t, t.text(kTitleSize), t.text(kLabelSize), t.text(kTickSize), t.scale};
}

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

void dashed_line(Draw2D& d, float x0, float y0, float x1, float y1, float width, Color c, float u) {
  const float len = std::hypot(x1 - x0, y1 - y0);
  if (len <= 0) return;
  const float dash = 8 * u, gap = 5 * u;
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

// Ticks over [lo, hi] whose labels, `extent(label)` pixels each along the axis, stay apart by
// a gap of their own size: fewer ticks where the axis is short for them.
std::vector<double> spaced_ticks(double lo, double hi, float pixels, const std::function<float(const std::string&, double)>& extent) {
  std::vector<double> ticks;
  for (int target = 6; target >= 2; --target) {
    ticks = nice_ticks(lo, hi, target);
    if (ticks.size() < 2) return ticks;
    const double step = ticks[1] - ticks[0];
    float widest = 0;
    for (double v : ticks) widest = std::max(widest, extent(tick_label(v, step), step));
    if (static_cast<float>(step / (hi - lo)) * pixels >= 2 * widest) return ticks;
  }
  return ticks;
}

// Draws title, axes box, grid, ticks and labels; returns the plotting area's frame.
// `x_names` wraps names to their slot (and the area makes room for their lines).
PlotFrame draw_axes(Draw2D& d, const Rect& b, const std::string& title, const std::string& xl, const std::string& yl,
                    double x0, double x1, double y0, double y1, const Palette& pal, const Style& st,
                    float right_margin = -1, const std::vector<std::string>* x_names = nullptr,
                    const std::vector<std::string>* y_names = nullptr, double name_offset = 0, bool label_above_right = false) {
  const float u = st.u, tick_lh = d.line_height(st.tick), label_lh = d.line_height(st.label);
  // Room above the area for the y label, or for a label over the colour bar (clear of the
  // bar's top tick label, which reaches half a line above the area).
  const float above = std::max(yl.empty() ? 0 : label_lh + 6 * u, label_above_right ? tick_lh * 1.5f + 4 * u : 0);
  const float top = b.y + (title.empty() ? 12 * u : 10 * u + d.line_height(st.title) + 8 * u) + above;
  // The y tick labels first: the left margin holds the widest.
  const float tick_len = 5 * u, tick_gap = 3 * u;
  float left = 40 * u, widest_y = 0;
  std::vector<double> yt;
  double ystep = 1;
  const float guess_h = b.bottom() - top - 60 * u;
  if (!y_names) {
    yt = spaced_ticks(y0, y1, guess_h, [&](const std::string&, double) { return tick_lh * 0.6f; });
    ystep = yt.size() > 1 ? yt[1] - yt[0] : 1;
    for (double v : yt) widest_y = std::max(widest_y, d.text_width(tick_label(v, ystep), st.tick));
  } else {
    for (auto& s : *y_names) widest_y = std::max(widest_y, d.text_width(s, st.tick));
  }
  left = std::max(left, widest_y + tick_len + tick_gap + 10 * u);
  // Category names wrap to their slot; the bottom margin holds their lines.
  std::vector<std::vector<std::string>> names;
  std::size_t name_lines = 1;
  const float guess_w = b.w - left - 20 * u;
  if (x_names && !x_names->empty()) {
    const float slot = guess_w / static_cast<float>(x1 - x0) * 0.92f;
    for (const auto& n : *x_names) {
      names.push_back(wrap_text(d, n, st.tick, slot));
      name_lines = std::max(name_lines, names.back().size());
    }
  }
  const float below = tick_len + 2 * u + tick_lh * static_cast<float>(name_lines) + (xl.empty() ? 0 : 6 * u + label_lh) + 10 * u;
  // The right margin holds the last x tick label's overhang.
  float right = right_margin >= 0 ? right_margin : 20 * u;
  PlotFrame f;
  f.area = {b.x + left, top, b.w - left - right, b.bottom() - below - top};
  f.x_min = x0, f.x_max = x1, f.y_min = y0, f.y_max = y1;
  std::vector<double> xt;
  double xstep = 1;
  if (!x_names) {
    xt = spaced_ticks(x0, x1, f.area.w, [&](const std::string& s, double) { return d.text_width(s, st.tick) * 0.75f; });
    xstep = xt.size() > 1 ? xt[1] - xt[0] : 1;
    if (!xt.empty() && right_margin < 0) {
      const float overhang = d.text_width(tick_label(xt.back(), xstep), st.tick) * 0.5f - (f.area.right() - f.px(xt.back())) + 4 * u;
      if (overhang > right - 4 * u) f.area.w -= overhang - (right - 4 * u);
    }
  }
  if (!title.empty()) d.text(b.x + b.w / 2, b.y + 10 * u, title, st.title, pal.text, Align::center);
  if (!yl.empty()) d.text(f.area.x, top - label_lh - 4 * u, yl, st.label, pal.text);
  const float names_bottom = f.area.bottom() + tick_len + 2 * u + tick_lh * static_cast<float>(name_lines);
  if (!xl.empty()) d.text(f.area.x + f.area.w / 2, names_bottom + 6 * u, xl, st.label, pal.text, Align::center);
  d.rect(f.area, pal.background);
  const float grid_w = st.theme.line(1);
  for (double v : xt) {
    const float x = std::round(f.px(v));
    d.line(x, f.area.y, x, f.area.bottom(), grid_w, pal.grid);
    d.line(x, f.area.bottom(), x, f.area.bottom() + tick_len, grid_w, pal.text);
    d.text(x, f.area.bottom() + tick_len + 2 * u, tick_label(v, xstep), st.tick, pal.text, Align::center);
  }
  for (std::size_t c = 0; c < names.size(); ++c) {
    const float x = std::round(f.px(static_cast<double>(c) + name_offset));
    if (name_offset == 0) d.line(x, f.area.bottom(), x, f.area.bottom() + tick_len, grid_w, pal.text);
    for (std::size_t k = 0; k < names[c].size(); ++k)
      d.text(x, f.area.bottom() + tick_len + 2 * u + tick_lh * static_cast<float>(k), names[c][k], st.tick, pal.text,
             Align::center);
  }
  if (!y_names) {
    // The y ticks again for the area's real height (the guess only sized the margin).
    const auto yt2 = spaced_ticks(y0, y1, f.area.h, [&](const std::string&, double) { return tick_lh * 0.6f; });
    const double step = yt2.size() > 1 ? yt2[1] - yt2[0] : 1;
    for (double v : yt2) {
      const float y = std::round(f.py(v));
      d.line(f.area.x, y, f.area.right(), y, grid_w, pal.grid);
      d.line(f.area.x - tick_len, y, f.area.x, y, grid_w, pal.text);
      d.text_centered_y(f.area.x - tick_len - tick_gap, y, tick_label(v, step), st.tick, pal.text, Align::right);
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

PlotFrame draw_line_plot(Draw2D& d, const Rect& bounds, const LinePlot& plot, const Palette& pal, float font_scale) {
  const Style st = style_of(bounds, font_scale);
  const float u = st.u;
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
                          plot.x_max.value_or(xr.hi), plot.y_min.value_or(yr.lo), plot.y_max.value_or(yr.hi), pal, st, -1,
                          plot.x_categories.empty() ? nullptr : &plot.x_categories);
  f.theme = st.theme;
  f.tick_size = st.tick;
  const float lw = 2 * u, marker = 4.5f * u, faint = 3 * u;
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
        if (std::isfinite(s.y[i])) d.disc(f.px(s.x[i]), f.py(s.y[i]), faint, s.color.with_alpha(90));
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
          dashed_line(d, f.px(s.x[i - 1]), f.py(s.y[i - 1]), f.px(s.x[i]), f.py(s.y[i]), lw, s.color, u);
        else
          d.line(f.px(s.x[i - 1]), f.py(s.y[i - 1]), f.px(s.x[i]), f.py(s.y[i]), lw, s.color);
      }
    for (size_t i = 0; i < n && i < s.err.size(); ++i) {
      if (!std::isfinite(s.y[i]) || !std::isfinite(s.err[i]) || s.err[i] <= 0) continue;
      const float x = f.px(s.x[i]), lo = f.py(s.y[i] - s.err[i]), hi = f.py(s.y[i] + s.err[i]);
      d.line(x, lo, x, hi, 1.5f * u, s.color);
      d.line(x - 4 * u, lo, x + 4 * u, lo, 1.5f * u, s.color);
      d.line(x - 4 * u, hi, x + 4 * u, hi, 1.5f * u, s.color);
    }
    if (marker_style(s.style))
      for (size_t i = 0; i < n; ++i)
        if (std::isfinite(s.y[i])) d.disc(f.px(s.x[i]), f.py(s.y[i]), marker, s.color);
  }
  d.clear_clip();
  d.rect_outline(f.area, st.theme.line(1), pal.text);
  d.note(BoxKind::frame, f.area, "plot area");

  if (plot.legend) {
    float w = 0;
    int entries = 0;
    for (const auto& s : plot.series)
      if (!s.label.empty()) {
        w = std::max(w, d.text_width(s.label, st.tick));
        ++entries;
      }
    if (entries > 0) {
      // Entries a line and 4 reference pixels apart, from 4 below the box's top; a 24-pixel
      // swatch 8 in from the box's left, the label 8 after it.
      const float lh = d.line_height(st.tick) + 4 * u, sw = 24 * u, inset = 8 * u;
      const Rect box = legend_box(plot, f, w + sw + 2 * inset + 12 * u, lh * entries + 8 * u);
      f.legend = box;
      d.rect(box, pal.background.with_alpha(230));
      d.rect_outline(box, st.theme.line(1), pal.grid);
      d.note(BoxKind::frame, box, "legend");
      float y = box.y + 4 * u + lh / 2;
      for (const auto& s : plot.series) {
        if (s.label.empty()) continue;
        const float x = box.x + inset, mid = x + sw / 2;
        if (s.style == SeriesStyle::bars) d.rect({x + 4 * u, y - 5 * u, 14 * u, 10 * u}, s.color.with_alpha(200));
        else if (s.style == SeriesStyle::faint_markers) d.disc(mid, y, faint, s.color.with_alpha(90));
        else if (s.style == SeriesStyle::dashed_markers) {
          // Two short dashes either side of the marker: the plot's 8 px dashes would put their
          // only gap under the marker and read as the solid lines_markers swatch.
          d.line(x, y, x + 4 * u, y, lw, s.color);
          d.line(x + 20 * u, y, x + sw, y, lw, s.color);
        } else if (dashed_style(s.style)) dashed_line(d, x, y, x + sw, y, lw, s.color, u);
        else if (s.style != SeriesStyle::markers) d.line(x, y, x + sw, y, lw, s.color);
        if (marker_style(s.style)) d.disc(mid, y, marker, s.color);
        d.text_centered_y(x + sw + inset, y, s.label, st.tick, pal.text);
        y += lh;
      }
    }
  }
  return f;
}

void draw_heat_map(Draw2D& d, const Rect& bounds, const HeatMap& map, const Palette& pal, float font_scale) {
  const Style st = style_of(bounds, font_scale);
  const float u = st.u;
  Range vr;
  for (double v : map.values) vr.add(v);
  const double lo = map.v_min.value_or(std::isfinite(vr.lo) ? vr.lo : 0.0);
  double hi = map.v_max.value_or(std::isfinite(vr.hi) ? vr.hi : 1.0);
  if (!(hi > lo)) hi = lo + 1;
  // The colour bar's margin: gap, bar, ticks and the widest tick label (or the bar's label).
  const auto ticks = nice_ticks(lo, hi, 5);
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1;
  float widest = 0;
  for (double v : ticks) widest = std::max(widest, d.text_width(tick_label(v, step), st.tick));
  const float bar_gap = 24 * u, bar_side = 18 * u;
  const float bar_w = bar_gap + bar_side + 7 * u + std::max(widest, d.text_width(map.colorbar_label, st.tick) - bar_side) + 12 * u;
  const PlotFrame f = draw_axes(d, bounds, map.title, map.x_label, map.y_label, 0, map.cols, 0, map.rows, pal, st, bar_w,
                                map.col_labels.empty() ? nullptr : &map.col_labels,
                                map.row_labels.empty() ? nullptr : &map.row_labels, 0.5, !map.colorbar_label.empty());
  const float cw = f.area.w / std::max(1, map.cols), ch = f.area.h / std::max(1, map.rows);
  for (int r = 0; r < map.rows; ++r)
    for (int c = 0; c < map.cols; ++c) {
      const double v = map.values[static_cast<size_t>(r) * map.cols + c];
      const Rect cell{f.area.x + c * cw, f.area.y + r * ch, cw, ch};
      if (std::isnan(v)) {
        d.rect(cell, pal.grid);
        d.line(cell.x, cell.bottom(), cell.right(), cell.y, st.theme.line(1), pal.muted_text.with_alpha(120));
      } else {
        d.rect(cell, sequential_color((v - lo) / (hi - lo)));
      }
    }
  for (size_t r = 0; r < map.row_labels.size(); ++r)
    d.text_centered_y(f.area.x - 8 * u, f.area.y + (r + 0.5f) * ch, map.row_labels[r], st.tick, pal.text, Align::right);
  d.rect_outline(f.area, st.theme.line(1), pal.text);
  d.note(BoxKind::solid, f.area, "heat map cells");

  // Colour bar: a vertical ramp with ticks.
  const Rect bar{f.area.right() + bar_gap, f.area.y, bar_side, f.area.h};
  const int steps = 64;
  for (int i = 0; i < steps; ++i) {
    const float y0 = bar.bottom() - bar.h * (i + 1) / steps, y1 = bar.bottom() - bar.h * i / steps;
    d.rect({bar.x, std::floor(y0), bar.w, std::ceil(y1) - std::floor(y0)}, sequential_color((i + 0.5) / steps));
  }
  d.rect_outline(bar, st.theme.line(1), pal.text);
  d.note(BoxKind::solid, bar, "colour bar");
  for (double v : ticks) {
    const float y = std::round(bar.bottom() - static_cast<float>((v - lo) / (hi - lo)) * bar.h);
    d.line(bar.right(), y, bar.right() + 4 * u, y, st.theme.line(1), pal.text);
    d.text_centered_y(bar.right() + 7 * u, y, tick_label(v, step), st.tick, pal.text);
  }
  if (!map.colorbar_label.empty())
    d.text(bar.x, bar.y - d.line_height(st.tick) * 1.5f - 2 * u, map.colorbar_label, st.tick, pal.text);
}

Image render_line_plot(Draw2D& d, const LinePlot& plot, int width, int height, float font_scale) {
  RenderTarget rt(width, height);
  rt.bind();
  const Palette pal;
  d.begin(width, height, pal.background);
  draw_line_plot(d, {0, 0, static_cast<float>(width), static_cast<float>(height)}, plot, pal, font_scale);
  d.end();
  return rt.read_top_down();
}

Image render_heat_map(Draw2D& d, const HeatMap& map, int width, int height, float font_scale) {
  RenderTarget rt(width, height);
  rt.bind();
  const Palette pal;
  d.begin(width, height, pal.background);
  draw_heat_map(d, {0, 0, static_cast<float>(width), static_cast<float>(height)}, map, pal, font_scale);
  d.end();
  return rt.read_top_down();
}

}  // namespace crawlerlab::render
