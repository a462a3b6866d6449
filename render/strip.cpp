#include "render/strip.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "render/png_sink.h"
#include "render/render_target.h"

namespace crawlerlab::render {

void StripSink::push(const Image& frame) {
  if (!parts_.empty() && frame.width != parts_.front().width) throw std::invalid_argument("strip: frames differ in width");
  parts_.push_back(top_down(frame));
}

Image StripSink::image() const { return stack_vertically(parts_); }

void StripSink::write(const std::filesystem::path& path) const { write_png(path, image()); }

Image render_strip(Draw2D& d, const std::vector<Crawler>& frames, const StripParams& sp) {
  if (frames.empty()) throw std::invalid_argument("strip: no frames");
  const Palette& pal = sp.palette;
  const float ts = sp.text_size;
  const Rect crawler_area{static_cast<float>(sp.label_width), 0, static_cast<float>(sp.width - sp.label_width - 8),
                          static_cast<float>(sp.panel_height)};
  // One camera for all panels: centred between the first and last centre of mass.
  const double center = 0.5 * (frames.front().center_of_mass() + frames.back().center_of_mass());
  const CrawlerView view = fit_view(frames.front().params(), crawler_area, center, 0.62);
  CrawlerSceneParams cp;
  cp.palette = pal;
  cp.readouts = false;
  cp.text_size = ts;
  const float head0 = static_cast<float>(crawler_area.x + crawler_area.w * 0.5 +
                                         (frames.front().positions().back() - center) * view.pixels_per_unit);
  StripSink sink;
  RenderTarget target(sp.width, sp.panel_height);
  if (!sp.title.empty()) {
    const int header_h = static_cast<int>(ts * 2.6f) & ~1;
    RenderTarget header(sp.width, header_h);
    header.bind();
    d.begin(sp.width, header_h, pal.background);
    d.text_centered_y(14, header_h * 0.5f, sp.title, ts * 1.15f, pal.text);
    d.end();
    sink.push(header.read_top_down());
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    target.bind();
    d.begin(sp.width, sp.panel_height, pal.background);
    draw_crawler(d, frames[i], nullptr, crawler_area, view, cp);
    // The head's first position through every panel: the crawler's progress reads against it.
    d.rect({std::round(head0), 0, 1, static_cast<float>(sp.panel_height)}, pal.failing.with_alpha(120));
    char label[64];
    std::snprintf(label, sizeof label, "t = %.1f", frames[i].time());
    d.text_centered_y(sp.label_width - 12, sp.panel_height * 0.5f, label, ts, pal.text, Align::right);
    if (i + 1 < frames.size()) d.rect({0, static_cast<float>(sp.panel_height - 1), static_cast<float>(sp.width), 1}, pal.grid);
    d.end();
    sink.push(target.read_top_down());
  }
  return sink.image();
}

}  // namespace crawlerlab::render
