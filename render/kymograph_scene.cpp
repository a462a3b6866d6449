#include "render/kymograph_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/layout.h"

namespace crawlerlab::render {

KymographChannel spring_channel(const Recorder& r, const Palette& pal) {
  return {"spring bits", "spring", r.springs(), r.spring_bits(), pal.compressed, pal.elongated,
          "compressed (0)", "elongated (1)"};
}

KymographChannel adhesion_channel(const Recorder& r, const Palette& pal) {
  return {"adhesion", "sucker", r.suckers(), r.adhesion(), pal.idle, pal.adhering, "idle (0)", "anchored (1)"};
}

KymographLayout kymograph_layout(const std::vector<KymographChannel>& channels, int steps, const KymographParams& kp) {
  KymographLayout l;
  const float ts = kp.text_size;
  l.columns = std::max(1, steps / std::max(1, kp.stride));
  const float left = std::round(ts * 4.2f), right = std::round(ts * 11.0f);
  const float title_h = std::round(kp.title.empty() ? ts * 0.8f : ts * 2.6f);
  const float channel_title = std::round(ts * 1.8f), axis_h = std::round(ts * 3.2f);
  float y = title_h;
  for (const KymographChannel& ch : channels) {
    y += channel_title;
    const float h = static_cast<float>(ch.count * kp.cell_height);
    l.plots.push_back({left, y, static_cast<float>(l.columns * kp.cell_width), h});
    y += h + axis_h;
  }
  l.width = static_cast<int>(left + l.columns * kp.cell_width + right);
  l.height = static_cast<int>(y + ts * 0.5f);
  l.width += l.width % 2;
  l.height += l.height % 2;
  return l;
}

void draw_kymograph(Draw2D& d, const std::vector<KymographChannel>& channels, int steps, const KymographParams& kp,
                    const KymographLayout& l) {
  const Palette& pal = kp.palette;
  const float ts = kp.text_size;
  d.begin(l.width, l.height, pal.background);
  if (!kp.title.empty()) d.text(l.plots.empty() ? 10 : l.plots[0].x, ts * 0.7f, kp.title, ts * 1.25f, pal.text);
  const int stride = std::max(1, kp.stride);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const KymographChannel& ch = channels[c];
    const Rect& r = l.plots[c];
    d.text(r.x, r.y - ts * 1.55f, ch.title + " (" + ch.index_label + " \xC3\x97 time)", ts, pal.text);
    d.text(r.x - 9, r.y - ts * 1.1f, ch.index_label, ts * 0.7f, pal.muted_text, Align::right);
    // Cells, index 0 at the bottom; runs of equal values along time become one rectangle.
    for (int i = 0; i < ch.count; ++i) {
      const float y = r.y + static_cast<float>((ch.count - 1 - i) * kp.cell_height);
      int run_start = 0;
      auto value = [&](int col) { return ch.values[static_cast<std::size_t>(col) * stride * ch.count + i]; };
      for (int col = 1; col <= l.columns; ++col) {
        if (col < l.columns && value(col) == value(run_start)) continue;
        d.rect({r.x + static_cast<float>(run_start * kp.cell_width), y, static_cast<float>((col - run_start) * kp.cell_width),
                static_cast<float>(kp.cell_height)},
               value(run_start) ? ch.one : ch.zero);
        run_start = col;
      }
    }
    // Frame and axes outside the cells, so no cell pixel is covered.
    const Color axis = pal.muted_text;
    d.rect({r.x - 1, r.y - 1, r.w + 2, 1}, axis);
    d.rect({r.x - 1, r.bottom(), r.w + 2, 1}, axis);
    d.rect({r.x - 1, r.y - 1, 1, r.h + 2}, axis);
    d.rect({r.right(), r.y - 1, 1, r.h + 2}, axis);
    // Index ticks: every index when they fit, else a nice step.
    const int itick = ch.count * kp.cell_height >= ch.count * (ts * 0.9f) ? 1 : static_cast<int>(nice_tick(ch.count, 6));
    for (int i = 0; i < ch.count; i += std::max(1, itick)) {
      const float y = r.y + (ch.count - 1 - i + 0.5f) * kp.cell_height;
      d.rect({r.x - 6, std::round(y), 5, 1}, axis);
      d.text_centered_y(r.x - 9, y, std::to_string(i), ts * 0.75f, pal.text, Align::right);
    }
    // Time ticks.
    const double t_end = kp.t0 + steps * kp.dt, span = steps * kp.dt;
    const double tick = nice_tick(span, std::max(2, static_cast<int>(r.w / (ts * 6))));
    for (double t = std::ceil(kp.t0 / tick) * tick; t <= t_end + 1e-9; t += tick) {
      const float x = std::round(r.x + static_cast<float>((t - kp.t0) / (stride * kp.dt)) * kp.cell_width);
      d.rect({x, r.bottom() + 1, 1, 5}, axis);
      d.text(x, r.bottom() + 7, format_number(tick < 1 ? "%.1f" : "%.0f", t), ts * 0.75f, pal.text, Align::center);
    }
    d.text(r.x + r.w * 0.5f, r.bottom() + 7 + ts * 1.05f, "time", ts * 0.8f, pal.muted_text, Align::center);
    // Legend to the right of the plot.
    const float lx = r.right() + ts * 1.2f, box = std::round(ts * 0.9f);
    const float ly = r.y + std::max(0.0f, (r.h - 2 * box - ts * 0.6f) * 0.5f);
    d.rect({lx, std::round(ly), box, box}, ch.one);
    d.rect_outline({lx, std::round(ly), box, box}, 1, axis);
    d.text_centered_y(lx + box + 6, ly + box * 0.5f, ch.one_label, ts * 0.8f, pal.text);
    const float ly2 = std::round(ly + box + ts * 0.6f);
    d.rect({lx, ly2, box, box}, ch.zero);
    d.rect_outline({lx, ly2, box, box}, 1, axis);
    d.text_centered_y(lx + box + 6, ly2 + box * 0.5f, ch.zero_label, ts * 0.8f, pal.text);
  }
  d.end();
}

bool kymograph_cell(const KymographLayout& l, const KymographParams& kp, const KymographChannel& ch, int channel, int x,
                    int y, int& step, int& index) {
  const Rect& r = l.plots[static_cast<std::size_t>(channel)];
  if (x < r.x || y < r.y || x >= r.right() || y >= r.bottom()) return false;
  step = (x - static_cast<int>(r.x)) / kp.cell_width * std::max(1, kp.stride);
  index = ch.count - 1 - (y - static_cast<int>(r.y)) / kp.cell_height;
  return true;
}

}  // namespace crawlerlab::render
