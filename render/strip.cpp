#include "render/strip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/crawler_legend.h"
#include "render/layout.h"
#include "render/png_sink.h"
#include "render/render_target.h"

namespace crawlerlab::render {

void StripSink::push(const Image& frame) {
  if (!parts_.empty() && frame.width != parts_.front().width) throw std::invalid_argument("strip: frames differ in width");
  parts_.push_back(top_down(frame));
}

Image StripSink::image() const { return stack_vertically(parts_); }

void StripSink::write(const std::filesystem::path& path) const { write_png(path, image()); }

Theme strip_theme(int width, float font_scale) { return {static_cast<float>(width) / 1280.0f, font_scale}; }

Image render_strip(Draw2D& d, const std::vector<Crawler>& frames, const StripParams& sp,
                   const std::vector<std::vector<std::uint8_t>>& failing) {
  if (frames.empty()) throw std::invalid_argument("strip: no frames");
  if (!failing.empty() && failing.size() != frames.size()) throw std::invalid_argument("strip: a failing mask per frame");
  const Palette& pal = sp.palette;
  const Theme theme = strip_theme(sp.width, sp.font_scale);
  const float u = theme.scale;
  const float ts = sp.text_size > 0 ? sp.text_size : theme.text(kLabelText), small = ts * 0.875f;
  const CrawlerParams& params = frames.front().params();
  const double x0 = length_scale(params);

  // Each panel's labels: its time, and how far the centre of mass has come since the first.
  std::vector<std::string> times, advances;
  float label_w = 0;
  for (const Crawler& c : frames) {
    times.push_back(format_number("t = %.1f ", c.time()) + kTimeUnit);
    advances.push_back(format_number("CM %+.2f x0", (c.center_of_mass() - frames.front().center_of_mass()) / x0 + 0.0));
    label_w = std::max({label_w, d.text_width(times.back(), ts), d.text_width(advances.back(), small)});
  }
  const float pad = std::round(12 * u);
  const float label_col = sp.label_width > 0 ? static_cast<float>(sp.label_width) : std::round(label_w + 2 * pad);
  const Rect crawler_area{label_col, 0, std::max(1.0f, sp.width - label_col - std::round(8 * u)),
                          static_cast<float>(sp.panel_height)};

  // One camera for all panels, holding the tail's leftmost and the head's rightmost place with
  // room for the "tail" and "head" labels; never closer than a video's camera.
  double lo = INFINITY, hi = -INFINITY;
  for (const Crawler& c : frames)
    for (double x : c.positions()) lo = std::min(lo, x), hi = std::max(hi, x);
  const double span = hi - lo + x0 * 0.5;
  const float side = std::round(70 * u);
  CrawlerView view = fit_view(params, crawler_area, 0.5 * (lo + hi));
  view.pixels_per_unit = std::min(view.pixels_per_unit, std::max(1.0, (crawler_area.w - 2 * side) / span));
  CrawlerSceneParams cp;
  cp.palette = pal;
  cp.readouts = false;
  cp.theme = theme;
  const float head0 = static_cast<float>(crawler_area.x + crawler_area.w * 0.5 +
                                         (frames.front().positions().back() - view.center_x) * view.pixels_per_unit);
  StripSink sink;
  if (!sp.title.empty()) {
    // The title, wrapped to the width, over the colour key.
    CrawlerLegend key;
    key.palette = pal;
    key.head_line = true;
    for (const auto& f : failing)
      for (std::uint8_t b : f) key.failing = key.failing || b != 0;
    key.theme = theme;
    const float title_size = ts * 1.15f, line = d.line_height(title_size);
    const std::vector<std::string> lines = wrap_text(d, sp.title, title_size, sp.width - 2 * pad);
    const float key_h = crawler_legend_height(d, sp.width - 2 * pad, key);
    // Even, as frames are.
    const int header_h = (static_cast<int>(std::ceil(pad * 0.75f + line * lines.size() + pad * 0.5f + key_h)) + 1) & ~1;
    RenderTarget header(sp.width, header_h);
    header.bind();
    d.begin(sp.width, header_h, pal.background);
    for (std::size_t i = 0; i < lines.size(); ++i) d.text(pad, std::round(pad * 0.75f + line * i), lines[i], title_size, pal.text);
    draw_crawler_legend(d, {pad, std::round(pad * 0.75f + line * lines.size() + pad * 0.25f), sp.width - 2 * pad, key_h}, key);
    d.end();
    sink.push(header.read_top_down());
  }
  RenderTarget target(sp.width, sp.panel_height);
  for (std::size_t i = 0; i < frames.size(); ++i) {
    target.bind();
    d.begin(sp.width, sp.panel_height, pal.background);
    cp.failing = failing.empty() ? std::vector<std::uint8_t>{} : failing[i];
    draw_crawler(d, frames[i], nullptr, crawler_area, view, cp);
    // The head's first position through every panel, dashed: the progress reads against it.
    const float w = theme.line(2), dash = std::round(8 * u);
    for (float y = 0; y < sp.panel_height; y += 2 * dash) d.rect({std::round(head0), y, w, dash}, pal.head_line.with_alpha(200));
    const float lh = d.line_height(ts), lh2 = d.line_height(small), top = std::round(sp.panel_height * 0.5f - (lh + lh2) * 0.5f);
    d.text(label_col - pad, top, times[i], ts, pal.text, Align::right);
    d.text(label_col - pad, top + lh, advances[i], small, pal.muted_text, Align::right);
    if (i + 1 < frames.size()) d.rect({0, static_cast<float>(sp.panel_height) - theme.line(1), static_cast<float>(sp.width), theme.line(1)}, pal.grid);
    d.end();
    sink.push(target.read_top_down());
  }
  return sink.image();
}

}  // namespace crawlerlab::render
