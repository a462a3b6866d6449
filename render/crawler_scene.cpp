#include "render/crawler_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/speed.h"
#include "render/layout.h"

namespace crawlerlab::render {

namespace {

// Sizes derived from the view, shared by the crawler and its strip so they line up.
struct BodyMetrics {
  float block_w, block_h;
};

BodyMetrics body_metrics(const CrawlerParams& p, const CrawlerView& v, float area_h) {
  const float spacing = static_cast<float>(length_scale(p) * v.pixels_per_unit);
  const float w = std::max(3.0f, std::round(spacing * 0.5f));
  return {w, std::clamp(std::round(w * 0.85f), 4.0f, std::round(area_h * 0.24f))};
}

float screen_x(const Rect& area, const CrawlerView& v, double x) {
  return static_cast<float>(area.x + area.w * 0.5 + (x - v.center_x) * v.pixels_per_unit);
}

}  // namespace

CrawlerView fit_view(const CrawlerParams& p, const Rect& area, double center_x, double fill) {
  const double length = (p.suckers - 1 + 0.5) * length_scale(p);
  return {center_x, area.w * fill / length};
}

double mean_speed(const Crawler& c, const Recorder& h) {
  if (h.size() == 0) return 0;
  const double dt = c.params().dt;
  const double t0 = h.time().front() - dt, cm0 = h.center_of_mass().front() - h.velocity().front() * dt;
  // Whole steps since the state before the first record: vbar is defined over steps, not time.
  const long long steps = std::llround((c.time() - t0) / dt);
  return steps > 0 ? crawling_speed(c.params(), cm0, c.center_of_mass(), steps) : 0;
}

void draw_crawler(Draw2D& d, const Crawler& c, const Recorder* history, const Rect& area, const CrawlerView& view,
                  const CrawlerSceneParams& sp) {
  const Palette& pal = sp.palette;
  const CrawlerParams& p = c.params();
  const float ts = sp.text_size > 0 ? sp.text_size : std::clamp(area.h * 0.075f, 12.0f, 24.0f);
  const BodyMetrics m = body_metrics(p, view, area.h);
  // The ground takes the lower part of the area; the body stands on it.
  const float ground_y = std::round(area.y + area.h * 0.66f);
  const float ground_h = std::min(area.bottom() - ground_y, std::round(ts * 2.4f));
  const float cy = std::round(ground_y - m.block_h * 0.5f);
  const double ppu = view.pixels_per_unit;

  d.set_clip(area);
  d.rect(area, pal.panel);

  // Ground: stripes one length unit wide and a ruler labelled in world units, fixed to the
  // world, so the ground scrolls when the crawler moves.
  d.rect({area.x, ground_y, area.w, ground_h}, pal.ground);
  const double world_left = view.center_x - area.w * 0.5 / ppu, world_right = view.center_x + area.w * 0.5 / ppu;
  for (double u = std::floor(world_left); u <= world_right; u += 1.0) {
    if (static_cast<long long>(std::floor(u)) % 2 == 0) {
      const float x0 = screen_x(area, view, u), x1 = screen_x(area, view, u + 1);
      d.rect({std::round(x0), std::round(ground_y + ts * 1.1f), std::round(x1) - std::round(x0), ground_h - std::round(ts * 1.1f)},
             pal.ground_stripe);
    }
  }
  const double label_step = nice_tick(world_right - world_left, 8);
  for (double u = std::ceil(world_left / label_step) * label_step; u <= world_right; u += label_step) {
    const float x = std::round(screen_x(area, view, u));
    d.rect({x, ground_y, 1, std::round(ts * 0.6f)}, pal.muted_text);
    d.text(x + 3, ground_y + 1, format_number("%.0f", u + 0.0), ts * 0.62f, pal.muted_text);
  }
  d.rect({area.x, ground_y, area.w, 1}, pal.idle_edge);

  auto x = c.positions();
  const int ns = c.suckers();
  const int drawn_springs = p.periodic ? ns - 1 : c.springs();
  std::vector<std::uint8_t> failing(static_cast<std::size_t>(ns), 0);
  if (history && history->size() > 0)
    std::copy_n(history->failing().end() - ns, ns, failing.begin());

  // Springs between the blocks' facing edges.
  const double a = amplitude(p);
  for (int k = 0; k < drawn_springs; ++k) {
    const float xl = screen_x(area, view, x[k]) + m.block_w * 0.5f, xr = screen_x(area, view, x[k + 1]) - m.block_w * 0.5f;
    const double s = std::clamp(c.tension(k) / (2 * a), -1.0, 1.0);
    const float w = std::max(2.0f, m.block_h * 0.34f * static_cast<float>(1.0 - 0.45 * s));
    const Color col = spring_color(pal, s);
    if (xr > xl) {
      d.rect({xl, cy - w * 0.5f, xr - xl, w}, col);
      // Four coils: their spacing shows the spring's length at a glance (when there is room).
      const Color coil = mix(col, pal.text, 0.35);
      if (xr - xl >= 20)
        for (int j = 1; j <= 4; ++j) {
          const float cx = xl + (xr - xl) * j / 5.0f;
          d.rect({std::round(cx - 1), std::round(cy - w * 0.95f), 2, std::round(w * 1.9f)}, coil);
        }
    }
  }

  // Rest lengths of the CPG: faint bars above the springs, alternating in height so that
  // neighbours do not merge.
  if (sp.rest_guides) {
    auto rest = c.rest_lengths();
    const Color guide = pal.muted_text.with_alpha(110);
    for (int k = 0; k < drawn_springs; ++k) {
      const double mid = 0.5 * (x[k] + x[k + 1]);
      const float x0 = screen_x(area, view, mid - rest[k] * 0.5), x1 = screen_x(area, view, mid + rest[k] * 0.5);
      const float y = std::round(cy - m.block_h * 0.5f - 7 - (k % 2) * 5);
      d.rect({x0, y, x1 - x0, 2}, guide);
      d.rect({x0, y - 3, 1.5f, 8}, guide);
      d.rect({x1 - 1.5f, y - 3, 1.5f, 8}, guide);
    }
  }

  // Suckers: anchored blocks press on the ground (with a footprint); idle ones float above it.
  auto adh = c.adhesion();
  const float lift = std::max(2.0f, std::round(m.block_h * 0.12f));
  for (int i = 0; i < ns; ++i) {
    const float sx = screen_x(area, view, x[i]);
    const bool on = adh[i] != 0;
    const Rect block{sx - m.block_w * 0.5f, cy - m.block_h * 0.5f - (on ? 0 : lift), m.block_w, m.block_h};
    if (on) {
      d.rect(block, pal.adhering);
      d.rect_outline(block, 1.5f, mix(pal.adhering, pal.text, 0.45));
      d.rect({block.x - 2, ground_y, block.w + 4, std::max(3.0f, lift)}, mix(pal.adhering, pal.text, 0.3));
    } else {
      d.rect(block, pal.idle);
      d.rect_outline(block, 1.5f, pal.idle_edge);
    }
    if (failing[i]) {
      d.rect_outline({block.x - 3, block.y - 3, block.w + 6, block.h + 6}, 2.5f, pal.failing);
      d.text(sx, block.y - ts * 1.55f, "\xC3\x97", ts * 1.1f, pal.failing, Align::center);
    }
  }

  // Centre of mass: a marker above the body and a trail of where it was (dots every 10 time units).
  // In a short area (stacked panels) the marker moves down rather than leave the area.
  const float cm_y = std::max(std::round(cy - m.block_h * 0.5f - ts * 1.3f - 12), std::round(area.y + 12));
  const float cm_x = screen_x(area, view, c.center_of_mass());
  if (history && history->size() > 1) {
    const auto& ht = history->time();
    const auto& hc = history->center_of_mass();
    const double t_now = c.time();
    const std::size_t n = history->size();
    std::size_t first = n - 1;
    while (first > 0 && t_now - ht[first - 1] <= sp.trail_time) --first;
    const float x_old = screen_x(area, view, hc[first]);
    d.rect({std::min(x_old, cm_x), cm_y - 1.5f, std::abs(cm_x - x_old), 3}, pal.center_of_mass.with_alpha(70));
    for (std::size_t i = first; i < n; ++i) {
      const double t = ht[i];
      if (std::fmod(t + 1e-9, 10.0) < p.dt * 0.999) {
        const double age = (t_now - t) / sp.trail_time;
        d.disc(screen_x(area, view, hc[i]), cm_y, 3.0f, pal.center_of_mass.with_alpha(static_cast<std::uint8_t>(200 - 150 * age)));
      }
    }
  }
  d.triangle(cm_x - 7, cm_y - 10, cm_x + 7, cm_y - 10, cm_x, cm_y + 2, pal.center_of_mass);
  d.text(cm_x + 10, cm_y - ts * 0.95f, "CM", ts * 0.7f, pal.muted_text);

  if (!sp.caption.empty()) d.text(area.x + 10, area.y + 6, sp.caption, ts, pal.text);
  if (sp.readouts) {
    const float rx = area.right() - 10;
    d.text(rx, area.y + 6, format_number("t = %.1f", c.time()), ts, pal.text, Align::right);
    if (history)
      d.text(rx, area.y + 8 + ts * 1.15f, format_number("mean speed %.4f x0/t", mean_speed(c, *history)), ts * 0.8f,
             pal.muted_text, Align::right);
  }
  d.clear_clip();
}

void draw_crawler_legend(Draw2D& d, const Rect& area, const Palette& pal, float ts, bool failing) {
  struct Item {
    Color fill, edge;
    const char* label;
  };
  std::vector<Item> items = {{pal.adhering, mix(pal.adhering, pal.text, 0.45), "sucker anchored"},
                             {pal.idle, pal.idle_edge, "sucker idle"},
                             {pal.compressed, pal.compressed, "spring compressed (bit 0)"},
                             {pal.elongated, pal.elongated, "spring elongated (bit 1)"}};
  if (failing) items.push_back({pal.panel, pal.failing, "failing sucker"});
  const float box = std::round(ts * 0.9f), gap = ts * 1.4f;
  float total = 0;
  for (const Item& it : items) total += box + 6 + d.text_width(it.label, ts) + gap;
  total -= gap;
  float x = std::round(area.x + (area.w - total) * 0.5f);
  const float y = std::round(area.y + (area.h - box) * 0.5f);
  for (const Item& it : items) {
    d.rect({x, y, box, box}, it.fill);
    d.rect_outline({x, y, box, box}, 1.5f, it.edge);
    x += box + 6;
    x += d.text_centered_y(x, y + box * 0.5f, it.label, ts, pal.text) + gap;
  }
}

void draw_space_time(Draw2D& d, const Recorder& h, const CrawlerParams& p, const Rect& area, const CrawlerView& view,
                     const SpaceTimeParams& sp) {
  const Palette& pal = sp.palette;
  const float ts = sp.text_size > 0 ? sp.text_size : std::clamp(area.h * 0.09f, 11.0f, 18.0f);
  d.set_clip(area);
  d.rect(area, pal.panel);
  const int ns = h.suckers(), nk = p.periodic ? ns - 1 : h.springs();
  const BodyMetrics m = body_metrics(p, view, area.h * 2.0f);
  const double x0 = length_scale(p), ppu = view.pixels_per_unit;
  // Columns sit under the suckers' mean places relative to the CM (the camera follows the CM).
  const float cx = area.x + area.w * 0.5f;
  auto sucker_x = [&](int i) { return cx + static_cast<float>((i - (ns - 1) * 0.5) * x0 * ppu); };
  const float top = std::round(area.y + ts * 1.5f), bottom = std::round(area.bottom() - 4);
  const int rows = static_cast<int>(bottom - top);
  const double dt = p.dt;
  const double steps_per_row = std::max(1e-9, sp.window_time / dt / rows);
  const long long n = static_cast<long long>(h.size());

  // The cells as one opaque image of the strip's pixels, copied in one blit: a quad per cell
  // costs llvmpipe a few microseconds, and shading the strip's pixels about 2 ms a frame.
  if (n > 0 && rows > 0) {
    // The image spans the columns only: beside them the panel's own fill shows, as it would
    // through the image.
    const int ax = static_cast<int>(std::lround(area.x)), aw = static_cast<int>(std::lround(area.w));
    const int bx = std::clamp(static_cast<int>(std::round(sucker_x(0) - m.block_w * 0.5f)), ax, ax + aw);
    const int bw = std::clamp(static_cast<int>(std::round(sucker_x(ns - 1) + m.block_w * 0.5f)), bx, ax + aw) - bx;
    Image& img = d.scratch_image(bw, rows, pal.panel.packed());  // bottom-up: row 0 is the oldest
    auto column = [&](float x0c, float x1c, const std::uint8_t* data, int stride, int index, Color one, Color zero) {
      const int l = std::max(0, static_cast<int>(std::round(x0c)) - bx), r = std::min(bw, static_cast<int>(std::round(x1c)) - bx);
      if (r <= l) return;
      for (int row = 0; row < rows; ++row) {
        const long long step = n - 1 - static_cast<long long>(row * steps_per_row);
        if (step < 0) break;  // older than the recording: the panel shows
        const Color c = data[step * stride + index] ? one : zero;
        std::uint8_t* px = img.row(rows - 1 - row);
        for (int x = l; x < r; ++x) {
          std::uint8_t* p = px + x * 4;
          p[0] = c.r, p[1] = c.g, p[2] = c.b, p[3] = c.a;
        }
      }
    };
    for (int i = 0; i < ns; ++i)
      column(sucker_x(i) - m.block_w * 0.5f, sucker_x(i) + m.block_w * 0.5f, h.adhesion().data(), ns, i, pal.adhering, pal.idle);
    for (int k = 0; k < nk; ++k)
      column(sucker_x(k) + m.block_w * 0.5f + 1, sucker_x(k + 1) - m.block_w * 0.5f - 1, h.spring_bits().data(), h.springs(), k,
             pal.elongated, pal.compressed);
    d.blit(bx, static_cast<int>(top), img);
  }
  // Time axis on the left: how long ago each row was.
  const float axis_x = std::round(sucker_x(0) - m.block_w * 0.5f - 8);
  d.rect({axis_x, top, 1, static_cast<float>(rows)}, pal.muted_text);
  const double tick = nice_tick(sp.window_time, 4);
  for (double ago = 0; ago <= sp.window_time + 1e-9; ago += tick) {
    const float y = std::round(top + static_cast<float>(ago / sp.window_time) * rows);
    d.rect({axis_x - 5, y, 5, 1}, pal.muted_text);
    d.text_centered_y(axis_x - 8, y, ago == 0 ? "now" : format_number("\xE2\x88\x92%.0f", ago), ts * 0.85f, pal.muted_text, Align::right);
  }
  d.text(area.x + 10, area.y + 3, "adhesion (under suckers) and spring bits (between), newest at the top", ts * 0.85f,
         pal.muted_text);
  d.clear_clip();
}

}  // namespace crawlerlab::render
