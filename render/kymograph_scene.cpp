#include "render/kymograph_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "render/layout.h"
#include "render/units.h"

namespace crawlerlab::render {

namespace {

// A text's width estimated without the font (the layout has none): DejaVu Sans averages under
// 0.62 em a character; the estimate only sizes the margin the legend takes.
float estimated_width(const std::string& s, float size) {
  float chars = 0;
  for (unsigned char c : s) chars += (c & 0xC0) != 0x80;
  return chars * 0.62f * size;
}

bool has_marks(const KymographChannel& ch) { return !ch.marks.empty() && ch.marks.size() == ch.values.size(); }

// The legend's entries of a channel, top to bottom: colour and label.
std::vector<std::pair<Color, std::string>> legend_of(const KymographChannel& ch) {
  std::vector<std::pair<Color, std::string>> e = {{ch.one, ch.one_label}, {ch.zero, ch.zero_label}};
  if (has_marks(ch)) e.insert(e.end(), {{ch.marked_one, ch.marked_one_label}, {ch.marked_zero, ch.marked_zero_label}});
  return e;
}

float text_of(const KymographParams& kp) { return kp.text_size * kp.theme.scale * kp.theme.font_scale; }

}  // namespace

Theme kymograph_theme(int cell_height, float font_scale) {
  return {std::clamp(static_cast<float>(cell_height) / 14.0f, 0.5f, 4.0f), font_scale};
}

KymographChannel spring_channel(const Recorder& r, const Palette& pal) {
  return {"spring bits", "spring", r.springs(), r.spring_bits(), pal.compressed, pal.elongated,
          "compressed (0)", "elongated (1)", {}, {}, {}, {}, {}};
}

KymographChannel adhesion_channel(const Recorder& r, const Palette& pal) {
  KymographChannel ch{"adhesion", "sucker", r.suckers(), r.adhesion(), pal.idle, pal.adhering, "idle (0)", "anchored (1)",
                      {}, pal.failing_idle, pal.failing, "idle, failing", "anchored, failing"};
  if (std::any_of(r.failing().begin(), r.failing().end(), [](std::uint8_t b) { return b != 0; })) ch.marks = r.failing();
  return ch;
}

KymographLayout kymograph_layout(const std::vector<KymographChannel>& channels, int steps, const KymographParams& kp) {
  KymographLayout l;
  const float ts = text_of(kp);
  l.columns = std::max(1, steps / std::max(1, kp.stride));
  // The legend's margin: a box, a gap and the longest label, beside the plot.
  float legend_w = 0;
  for (const KymographChannel& ch : channels)
    for (const auto& [c, label] : legend_of(ch)) legend_w = std::max(legend_w, estimated_width(label, ts * 0.8f));
  const float left = std::round(ts * 4.2f), right = std::round(ts * 1.2f + ts * 0.9f + ts * 0.4f + legend_w + ts);
  const float title_h = std::round(kp.title.empty() ? ts * 0.8f : ts * 2.6f);
  const float channel_title = std::round(ts * 1.8f), axis_h = std::round(ts * 3.2f);
  float y = title_h;
  for (const KymographChannel& ch : channels) {
    y += channel_title;
    // At least the legend's height, so that the next channel's title stays clear of it.
    const float h = static_cast<float>(ch.count * kp.cell_height);
    l.plots.push_back({left, y, static_cast<float>(l.columns * kp.cell_width), h});
    const float legend_h = static_cast<float>(legend_of(ch).size()) * ts * 1.5f;
    y += std::max(h, legend_h) + axis_h;
  }
  l.width = static_cast<int>(left + l.columns * kp.cell_width + right);
  // Wide enough for the title and the channels' titles over a short recording.
  float titles = kp.title.empty() ? 0 : estimated_width(kp.title, ts * 1.25f);
  for (const KymographChannel& ch : channels)
    titles = std::max(titles, estimated_width(ch.title + " (" + ch.index_label + " x time)", ts));
  l.width = std::max(l.width, static_cast<int>(std::ceil(left + titles + ts)));
  l.height = static_cast<int>(y + ts * 0.5f);
  l.width += l.width % 2;
  l.height += l.height % 2;
  return l;
}

void draw_kymograph(Draw2D& d, const std::vector<KymographChannel>& channels, int steps, const KymographParams& kp,
                    const KymographLayout& l) {
  const Palette& pal = kp.palette;
  const float ts = text_of(kp), u = kp.theme.scale;
  const float line = kp.theme.line(1);
  d.begin(l.width, l.height, pal.background);
  if (!kp.title.empty()) d.text(l.plots.empty() ? 10 : l.plots[0].x, ts * 0.7f, kp.title, ts * 1.25f, pal.text);
  const int stride = std::max(1, kp.stride);
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const KymographChannel& ch = channels[c];
    const Rect& r = l.plots[c];
    const bool marked = has_marks(ch);
    d.text(r.x, r.y - ts * 1.55f, ch.title + " (" + ch.index_label + " \xC3\x97 time)", ts, pal.text);
    d.text(r.x - 9 * u, r.y - ts * 1.1f, ch.index_label, ts * 0.7f, pal.muted_text, Align::right);
    // Cells, index 0 at the bottom; runs of one colour along time become one rectangle.
    for (int i = 0; i < ch.count; ++i) {
      const float y = r.y + static_cast<float>((ch.count - 1 - i) * kp.cell_height);
      auto colour = [&](int col) {
        const std::size_t k = static_cast<std::size_t>(col) * stride * ch.count + i;
        const bool on = ch.values[k] != 0;
        if (marked && ch.marks[k]) return on ? ch.marked_one : ch.marked_zero;
        return on ? ch.one : ch.zero;
      };
      int run_start = 0;
      for (int col = 1; col <= l.columns; ++col) {
        if (col < l.columns && colour(col).packed() == colour(run_start).packed()) continue;
        d.rect({r.x + static_cast<float>(run_start * kp.cell_width), y, static_cast<float>((col - run_start) * kp.cell_width),
                static_cast<float>(kp.cell_height)},
               colour(run_start));
        run_start = col;
      }
    }
    // Frame and axes outside the cells, so no cell pixel is covered.
    const Color axis = pal.muted_text;
    d.rect({r.x - line, r.y - line, r.w + 2 * line, line}, axis);
    d.rect({r.x - line, r.bottom(), r.w + 2 * line, line}, axis);
    d.rect({r.x - line, r.y - line, line, r.h + 2 * line}, axis);
    d.rect({r.right(), r.y - line, line, r.h + 2 * line}, axis);
    d.note(BoxKind::solid, {r.x - line, r.y - line, r.w + 2 * line, r.h + 2 * line}, ch.title + " cells");
    // Index ticks: every index when their labels fit, else a nice step that keeps them apart.
    const float label_h = d.line_height(ts * 0.75f);
    const int itick = kp.cell_height >= label_h * 1.15f
                          ? 1
                          : std::max(1, static_cast<int>(nice_step_at_least(label_h * 1.15f / kp.cell_height)));
    const float tick = std::round(5 * u);
    for (int i = 0; i < ch.count; i += itick) {
      const float y = r.y + (ch.count - 1 - i + 0.5f) * kp.cell_height;
      d.rect({r.x - line - tick, std::round(y), tick, line}, axis);
      d.text_centered_y(r.x - line - tick - 3 * u, y, std::to_string(i), ts * 0.75f, pal.text, Align::right);
    }
    // Time ticks, in zeta0/kappa, their labels apart by at least twice the widest.
    const double t_end = kp.t0 + steps * kp.dt, span = steps * kp.dt;
    const float label_w = d.text_width(format_number("%.0f", std::max(std::abs(kp.t0), std::abs(t_end))) + "0", ts * 0.75f);
    const double step = nice_step_at_least(span * (2 * label_w) / std::max(1.0f, r.w));
    for (double t = std::ceil(kp.t0 / step - 1e-9) * step; t <= t_end + 1e-9; t += step) {
      const float x = std::round(r.x + static_cast<float>((t - kp.t0) / (stride * kp.dt)) * kp.cell_width);
      d.rect({x, r.bottom() + line, line, tick}, axis);
      d.text(x, r.bottom() + line + tick + 2 * u, format_number(step < 1 ? "%.1f" : "%.0f", t), ts * 0.75f, pal.text,
             Align::center);
    }
    d.text(r.x + r.w * 0.5f, r.bottom() + line + tick + 2 * u + ts * 1.05f, std::string("time (") + kTimeUnit + ")", ts * 0.8f,
           pal.muted_text, Align::center);
    // Legend to the right of the plot, one entry a line.
    const auto entries = legend_of(ch);
    const float lx = r.right() + ts * 1.2f, box = std::round(ts * 0.9f), pitch = ts * 1.5f;
    const float ly = r.y + std::max(0.0f, (r.h - entries.size() * pitch) * 0.5f);
    for (std::size_t e = 0; e < entries.size(); ++e) {
      const float y = std::round(ly + e * pitch);
      d.rect({lx, y, box, box}, entries[e].first);
      d.rect_outline({lx, y, box, box}, line, axis);
      d.text_centered_y(lx + box + ts * 0.4f, y + box * 0.5f, entries[e].second, ts * 0.8f, pal.text);
    }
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
