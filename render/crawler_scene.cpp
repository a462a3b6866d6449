#include "render/crawler_scene.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/speed.h"
#include "render/layout.h"

namespace crawlerlab::render {

namespace {

// The smallest factor a short panel shrinks the theme's sizes by; below it text would no
// longer read, and the panel is simply too short. Text a font scale enlarged may shrink by
// that scale more: back to the frame's own sizes before these give way.
constexpr float kMinFit = 0.5f;

float min_fit(const Theme& t) { return kMinFit / std::max(1.0f, t.font_scale); }

// Lengths (margins, markers) shrink with the text only once it is back to the frame's own size.
float length_fit(const Theme& t, float f) { return std::clamp(f * std::max(1.0f, t.font_scale), kMinFit, 1.0f); }

float screen_x(const Rect& area, const CrawlerView& v, double x) {
  return static_cast<float>(area.x + area.w * 0.5 + (x - v.center_x) * v.pixels_per_unit);
}

// A sucker block's width from the view: half the suckers' spacing (shared with the live strip's
// columns, so that they line up).
float block_width(const CrawlerParams& p, const CrawlerView& v) {
  return std::max(3.0f, std::round(static_cast<float>(length_scale(p) * v.pixels_per_unit) * 0.5f));
}

// `r` cut to `clip` (zero size when they do not meet).
Rect intersect(const Rect& r, const Rect& clip) {
  const float x0 = std::max(r.x, clip.x), y0 = std::max(r.y, clip.y);
  const float x1 = std::min(r.right(), clip.right()), y1 = std::min(r.bottom(), clip.bottom());
  return x1 > x0 && y1 > y0 ? Rect{x0, y0, x1 - x0, y1 - y0} : Rect{};
}

// Where the header's read-outs go: each on line 0, 1 or 2 (the caption is on line 0), or -1.
struct Header {
  int time_line = -1, speed_line = -1, lines = 0;
};

// The first arrangement, from one line to three, in which every line fits in `width`.
Header plan_header(float width, float gap, float caption_w, float time_w, float speed_w) {
  const bool caption = caption_w > 0, time = time_w > 0, speed = speed_w > 0;
  const int options[][2] = {{0, 0}, {0, 1}, {1, 1}, {1, 2}};
  Header best;
  for (const auto& o : options) {
    float line[3] = {caption ? caption_w : 0, 0, 0};
    auto add = [&](int l, float w) { line[l] += (line[l] > 0 ? gap : 0) + w; };
    if (time) add(o[0], time_w);
    if (speed) add(o[1], speed_w);
    Header h{time ? o[0] : -1, speed ? o[1] : -1, 0};
    h.lines = std::max({caption ? 1 : 0, h.time_line + 1, h.speed_line + 1});
    best = h;
    if (line[0] <= width && line[1] <= width && line[2] <= width) return h;
  }
  return best;
}

// Sizes and rows of one crawler panel, for the factor `f` on the theme's sizes.
struct PanelLayout {
  float f = 1, u = 1;             // the factor, and theme.scale * f: pixels per reference pixel
  float caption = 0, small = 0;   // text sizes
  Header header;
  bool cm_in_header = false;      // the centre-of-mass marker between the caption and the read-outs
  bool ruler_labels = true;
  float header_top = 0, line_h = 0;
  float cm_y = 0, block_h = 0, lift = 0, cy = 0, ground_y = 0, tick = 0;
  bool fits = false;
};

// What the panel holds, measured at the base text size (factor 1).
struct PanelContent {
  float block_w = 0;
  float caption_w = 0, time_w = 0, speed_w = 0;
  float cm_left = 0, cm_right = 0;  // the marker, its trail and its label, in pixels from the area's left (at f = 1)
};

PanelLayout plan_panel(const Draw2D& d, const Rect& area, const CrawlerSceneParams& sp, const PanelContent& pc, float f,
                       bool cm_in_header, bool ruler_labels) {
  PanelLayout l;
  l.f = f;
  l.u = sp.theme.scale * length_fit(sp.theme, f);
  l.caption = (sp.text_size > 0 ? sp.text_size : sp.theme.text(kCaptionText)) * f;
  l.small = l.caption * (kSmallText / kCaptionText);
  l.ruler_labels = ruler_labels;
  const float u = l.u, pad_x = 10 * u, gap = 16 * u;
  // Text widths grow with the size: the widths at the base size, times f.
  l.header = plan_header(area.w - 2 * pad_x, gap, pc.caption_w * f, pc.time_w * f, pc.speed_w * f);
  l.line_h = d.line_height(l.caption);
  if (cm_in_header) {
    // Only beside one line of header, clear of its texts on both sides.
    const float caption_right = pc.caption_w * f + pad_x + gap;
    float readouts = 0;
    if (l.header.time_line == 0) readouts += pc.time_w * f;
    if (l.header.speed_line == 0) readouts += gap + pc.speed_w * f;
    const float readouts_left = area.w - pad_x - readouts - gap;
    if (l.header.lines > 1 || pc.cm_left < caption_right || pc.cm_right > readouts_left) return l;
  }
  l.cm_in_header = cm_in_header;
  const float pad = 6 * u, header_h = l.header.lines > 0 ? l.header.lines * l.line_h + (l.header.lines - 1) * 2 * u : 0;
  const float cm_row = std::max(12 * u, d.line_height(l.small));
  const float top_rows = cm_in_header ? std::max(header_h, cm_row) + 4 * u : header_h + (header_h > 0 ? 4 * u : 0) + cm_row + 4 * u;
  const float guides = sp.rest_guides ? 16 * u : 0;
  l.tick = std::round(6 * u);
  const float ground_min = l.tick + (ruler_labels ? d.line_height(l.small) + 3 * u : 2 * u);
  // The blocks as the view makes them, squeezed (down to 12 reference pixels) before the text shrinks.
  const float want = std::max(4.0f, std::round(pc.block_w * 0.85f));
  const float least = std::max(4.0f, std::min(want, std::round(12 * sp.theme.scale)));
  auto lift_of = [](float h) { return std::max(2.0f, std::round(h * 0.12f)); };
  auto needed = [&](float h) { return pad + top_rows + guides + 4 * u + lift_of(h) + h + ground_min; };
  float bh = want;
  if (needed(bh) > area.h) bh = std::max(least, std::round(bh - (needed(bh) - area.h)));
  l.block_h = bh;
  l.lift = lift_of(bh);
  float spare = area.h - needed(bh);
  l.fits = spare >= 0;
  spare = std::max(0.0f, spare);
  // The ground takes up to a third of the panel; what is left goes above the body.
  const float ground_h = std::min(ground_min + spare, std::max(ground_min, std::round(area.h * 0.34f)));
  l.header_top = area.y + pad;
  l.ground_y = std::round(area.bottom() - ground_h);
  l.cy = std::round(l.ground_y - bh * 0.5f);
  const float body_top = l.cy - bh * 0.5f - l.lift;
  l.cm_y = cm_in_header ? std::round(l.header_top + (header_h > 0 ? l.line_h : cm_row) * 0.5f)
                        : std::round(body_top - 4 * u - guides - 4 * u - cm_row * 0.5f);
  return l;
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
  const double ppu = view.pixels_per_unit;
  const float block_w = block_width(p, view);

  // The header's texts at the theme's caption size; the panel's factor scales them all alike.
  const float base = sp.text_size > 0 ? sp.text_size : sp.theme.text(kCaptionText);
  const std::string time_text = format_number("t = %.1f ", c.time()) + kTimeUnit;
  // No mean speed before the first step: there is nothing to average yet.
  const std::string speed_text = history && history->size() > 0
                                     ? format_number("mean speed %.4f ", mean_speed(c, *history)) + kSpeedUnit
                                     : std::string();
  PanelContent pc;
  pc.block_w = block_w;
  pc.caption_w = sp.caption.empty() ? 0 : d.text_width(sp.caption, base);
  pc.time_w = sp.readouts ? d.text_width(time_text, base) : 0;
  pc.speed_w = sp.readouts && !speed_text.empty() ? d.text_width(speed_text, base) : 0;
  // The centre of mass now and where its trail starts.
  const float cm_x = screen_x(area, view, c.center_of_mass());
  float trail_x = cm_x;
  std::size_t trail_first = 0;
  if (history && history->size() > 1) {
    const auto& ht = history->time();
    std::size_t first = history->size() - 1;
    while (first > 0 && c.time() - ht[first - 1] <= sp.trail_time) --first;
    trail_first = first;
    trail_x = screen_x(area, view, history->center_of_mass()[first]);
  }
  {
    const float unit = sp.theme.scale, label = d.text_width("CM", base * kSmallText / kCaptionText);
    pc.cm_left = std::min(trail_x, cm_x) - area.x - 7 * unit - (trail_x > cm_x + 1 ? label + 3 * unit : 0);
    pc.cm_right = std::max(trail_x, cm_x) - area.x + 7 * unit + (trail_x > cm_x + 1 ? 0 : label + 3 * unit);
  }
  // The theme's sizes when they fit; else, in turn: the marker beside the header, no ruler
  // numbers, smaller sizes (to kMinFit).
  PanelLayout l;
  bool done = false;
  for (float f = 1; f >= min_fit(sp.theme) - 1e-6f && !done; f -= 0.05f)
    for (const auto& [merge, labels] : {std::pair{false, true}, std::pair{true, true}, std::pair{true, false}}) {
      l = plan_panel(d, area, sp, pc, f, merge, labels);
      if (l.fits) {
        done = true;
        break;
      }
    }
  const float u = l.u, ts = l.caption, small = l.small;
  const float ground_y = l.ground_y, cy = l.cy, bh = l.block_h;

  d.set_clip(area);
  d.rect(area, pal.panel);
  d.note(BoxKind::frame, area, "panel");

  // Ground: stripes one length unit wide and a ruler labelled in world units, fixed to the
  // world, so the ground scrolls when the crawler moves.
  const float ground_h = area.bottom() - ground_y;
  const Rect ground{area.x, ground_y, area.w, ground_h};
  d.rect(ground, pal.ground);
  const float label_top = ground_y + l.tick + 1;
  const float label_bottom = label_top + d.line_height(small);
  // Stripes under the labels where there is room, else under the whole ground.
  const float stripe_y = std::round(ground_h - (label_bottom - ground_y) >= 6 * u ? label_bottom + 2 * u : ground_y + 1);
  const double world_left = view.center_x - area.w * 0.5 / ppu, world_right = view.center_x + area.w * 0.5 / ppu;
  for (double x = std::floor(world_left); x <= world_right; x += 1.0) {
    if (static_cast<long long>(std::floor(x)) % 2 == 0) {
      const float x0 = std::round(screen_x(area, view, x)), x1 = std::round(screen_x(area, view, x + 1));
      d.rect({x0, stripe_y, x1 - x0, area.bottom() - stripe_y}, pal.ground_stripe);
    }
  }
  d.note(BoxKind::solid, intersect(ground, area), "ruler", "ruler");
  d.set_layout_group("ruler");
  // Whole length units, as many labels as fit with a gap of one and a half times their width.
  const float label_w = d.text_width("-00", small) + 3 * u;
  const double label_step = std::max(1.0, nice_step_at_least(label_w * 2.5 / ppu));
  const float tick_w = sp.theme.line(1);
  for (double x = std::ceil(world_left / label_step) * label_step; x <= world_right; x += label_step) {
    const float sx = std::round(screen_x(area, view, x));
    d.rect({sx, ground_y, tick_w, l.tick}, pal.muted_text);
    const std::string label = format_number("%.0f", x + 0.0);
    // A label the panel's edge would cut is left out.
    if (l.ruler_labels && sx + 3 * u + d.text_width(label, small) <= area.right() - 2 * u)
      d.text(sx + 3 * u, label_top, label, small, pal.muted_text);
  }
  d.set_layout_group({});
  d.rect({area.x, ground_y, area.w, tick_w}, pal.idle_edge);

  auto x = c.positions();
  const int ns = c.suckers();
  const int drawn_springs = p.periodic ? ns - 1 : c.springs();
  std::vector<std::uint8_t> failing(static_cast<std::size_t>(ns), 0);
  if (history && history->size() > 0) std::copy_n(history->failing().end() - ns, ns, failing.begin());
  else if (sp.failing.size() == static_cast<std::size_t>(ns)) failing = sp.failing;

  // Springs between the blocks' facing edges.
  const double a = amplitude(p);
  for (int k = 0; k < drawn_springs; ++k) {
    const float xl = screen_x(area, view, x[k]) + block_w * 0.5f, xr = screen_x(area, view, x[k + 1]) - block_w * 0.5f;
    const double s = std::clamp(c.tension(k) / (2 * a), -1.0, 1.0);
    const float w = std::max(2.0f, bh * 0.34f * static_cast<float>(1.0 - 0.45 * s));
    const Color col = spring_color(pal, s);
    if (xr > xl) {
      d.rect({xl, cy - w * 0.5f, xr - xl, w}, col);
      // Four coils: their spacing shows the spring's length at a glance (when there is room).
      const Color coil = mix(col, pal.text, 0.35);
      const float coil_w = std::max(1.0f, std::round(2 * u));
      if (xr - xl >= 10 * coil_w)
        for (int j = 1; j <= 4; ++j) {
          const float cx = xl + (xr - xl) * j / 5.0f;
          d.rect({std::round(cx - coil_w * 0.5f), std::round(cy - w * 0.95f), coil_w, std::round(w * 1.9f)}, coil);
        }
    }
  }

  // Rest lengths of the CPG: faint brackets above the suckers, alternating in height so that
  // neighbours do not merge.
  const float body_top = cy - bh * 0.5f - l.lift;
  float top = body_top;
  if (sp.rest_guides) {
    auto rest = c.rest_lengths();
    const Color guide = pal.muted_text.with_alpha(110);
    const float bar = sp.theme.line(2), end = std::max(1.0f, 1.5f * u);
    for (int k = 0; k < drawn_springs; ++k) {
      const double mid = 0.5 * (x[k] + x[k + 1]);
      const float x0 = screen_x(area, view, mid - rest[k] * 0.5), x1 = screen_x(area, view, mid + rest[k] * 0.5);
      const float y = std::round(body_top - 9 * u - (k % 2) * 5 * u);
      d.rect({x0, y, x1 - x0, bar}, guide);
      d.rect({x0, y - 3 * u, end, 8 * u}, guide);
      d.rect({x1 - end, y - 3 * u, end, 8 * u}, guide);
      top = std::min(top, y - 3 * u);
    }
  }

  // Suckers: anchored blocks press on the ground (with a footprint); idle ones float above it.
  // Failing ones are framed and crossed out in the failing colour.
  auto adh = c.adhesion();
  const float edge = std::max(1.0f, 1.5f * u), foot = std::min(l.tick, std::max(2.0f, std::round(4 * u)));
  float left = area.right(), right = area.x;
  for (int i = 0; i < ns; ++i) {
    const float sx = screen_x(area, view, x[i]);
    const bool on = adh[i] != 0;
    const Rect block{sx - block_w * 0.5f, cy - bh * 0.5f - (on ? 0 : l.lift), block_w, bh};
    if (on) {
      d.rect(block, pal.adhering);
      d.rect_outline(block, edge, mix(pal.adhering, pal.text, 0.45));
      d.rect({block.x - 2 * u, ground_y, block.w + 4 * u, foot}, mix(pal.adhering, pal.text, 0.3));
    } else {
      d.rect(block, pal.idle);
      d.rect_outline(block, edge, pal.idle_edge);
    }
    if (failing[i]) {
      const float m = 3 * u;
      d.rect_outline({block.x - m, block.y - m, block.w + 2 * m, block.h + 2 * m}, std::max(1.5f, 2.5f * u), pal.failing);
      const float lw = std::max(1.5f, 2 * u);
      d.line(block.x, block.y, block.right(), block.bottom(), lw, pal.failing);
      d.line(block.x, block.bottom(), block.right(), block.y, lw, pal.failing);
    }
    left = std::min(left, block.x - 3 * u);
    right = std::max(right, block.right() + 3 * u);
  }
  const Rect body{left, top - 3 * u, right - left, ground_y + foot - (top - 3 * u)};
  d.note(BoxKind::solid, intersect(body, area), "crawler");

  // "tail" and "head" beside the end suckers, and an arrow for the direction of travel (the
  // head leads, +x), where they fit in the panel.
  if (sp.body_labels && ns > 1) {
    const float gap = 6 * u, tail_w = d.text_width("tail", small), head_w = d.text_width("head", small);
    // Level with the body, but above the ground where the blocks are thin.
    const float ly = std::min(cy, ground_y - d.line_height(small) * 0.5f - u);
    const float tail_x = screen_x(area, view, x[0]) - block_w * 0.5f - gap;
    if (tail_x - tail_w >= area.x + 2 * u) d.text_centered_y(tail_x, ly, "tail", small, pal.muted_text, Align::right);
    const float head_x = screen_x(area, view, x[ns - 1]) + block_w * 0.5f + gap, arrow = 18 * u;
    if (head_x + head_w + gap + arrow <= area.right() - 2 * u) {
      d.text_centered_y(head_x, ly, "head", small, pal.muted_text);
      const float ax = head_x + head_w + gap * 0.5f, tip = ax + arrow, half = 4.5f * u;
      d.line(ax, ly, tip - half, ly, sp.theme.line(2), pal.muted_text);
      d.triangle(tip - 2 * half, ly - half, tip - 2 * half, ly + half, tip, ly, pal.muted_text);
      d.note(BoxKind::mark, {ax, ly - half, tip - ax, 2 * half}, "direction of travel");
    }
  }

  // Centre of mass: a marker above the body and a trail of where it was (dots every 10 time
  // units), in its own row, clear of the brackets and of the header.
  const float cm_y = l.cm_y;
  if (history && history->size() > 1) {
    const auto& ht = history->time();
    const auto& hc = history->center_of_mass();
    const double t_now = c.time();
    const std::size_t n = history->size(), first = trail_first;
    const float th = std::max(1.0f, std::round(3 * u));
    const Rect trail{std::min(trail_x, cm_x), cm_y - th * 0.5f, std::abs(cm_x - trail_x), th};
    d.rect(trail, pal.center_of_mass.with_alpha(70));
    d.note(BoxKind::mark, intersect(trail, area), "centre-of-mass trail", "cm");
    for (std::size_t i = first; i < n; ++i) {
      const double t = ht[i];
      if (std::fmod(t + 1e-9, 10.0) < p.dt * 0.999) {
        const double age = (t_now - t) / sp.trail_time;
        d.disc(screen_x(area, view, hc[i]), cm_y, 3.0f * u,
               pal.center_of_mass.with_alpha(static_cast<std::uint8_t>(200 - 150 * age)));
      }
    }
  }
  const float mw = 7 * u, mh = 6 * u;
  d.triangle(cm_x - mw, cm_y - mh, cm_x + mw, cm_y - mh, cm_x, cm_y + mh, pal.center_of_mass);
  d.note(BoxKind::mark, {cm_x - mw, cm_y - mh, 2 * mw, 2 * mh}, "centre of mass", "cm");
  // The label on the side the trail does not take.
  d.set_layout_group("cm");
  if (trail_x > cm_x + 1) d.text_centered_y(cm_x - mw - 3 * u, cm_y, "CM", small, pal.muted_text, Align::right);
  else d.text_centered_y(cm_x + mw + 3 * u, cm_y, "CM", small, pal.muted_text);
  d.set_layout_group({});

  // Caption top left; time and mean speed top right, on the caption's line when they fit.
  const float pad_x = 10 * u, rx = area.right() - pad_x;
  auto line_top = [&](int line) { return l.header_top + line * (l.line_h + 2 * u); };
  if (!sp.caption.empty()) d.text(area.x + pad_x, line_top(0), sp.caption, ts, pal.text);
  if (sp.readouts) {
    float time_left = rx;
    if (l.header.time_line >= 0) time_left = rx - d.text(rx, line_top(l.header.time_line), time_text, ts, pal.text, Align::right);
    if (l.header.speed_line >= 0) {
      const bool beside = l.header.speed_line == l.header.time_line;
      d.text(beside ? time_left - 16 * u : rx, line_top(l.header.speed_line), speed_text, ts, pal.muted_text, Align::right);
    }
  }
  d.clear_clip();
}

void draw_space_time(Draw2D& d, const Recorder& h, const CrawlerParams& p, const Rect& area, const CrawlerView& view,
                     const SpaceTimeParams& sp) {
  const Palette& pal = sp.palette;
  const float base = sp.text_size > 0 ? sp.text_size : sp.theme.text(kSmallText);
  // A strip too short for its two end labels ("now" and the oldest) draws its text smaller
  // (not below kMinFit); a short one keeps its size with fewer labels.
  float f = 1, ts = base, lh = d.line_height(ts), u = sp.theme.scale;
  auto rows_for = [&](float lh_, float u_) { return area.h - 2 * 3 * u_ - lh_ * 2; };
  while (f > min_fit(sp.theme) && rows_for(lh, u) < lh * 1.5f) {
    f -= 0.05f;
    ts = base * f, lh = d.line_height(ts), u = sp.theme.scale * length_fit(sp.theme, f);
  }
  d.set_clip(area);
  d.rect(area, pal.panel);
  d.note(BoxKind::frame, area, "strip panel");
  const int ns = h.suckers(), nk = p.periodic ? ns - 1 : h.springs();
  const float block_w = block_width(p, view);
  const double x0 = length_scale(p), ppu = view.pixels_per_unit;
  // Columns sit under the suckers' mean places relative to the CM (the camera follows the CM).
  const float cx = area.x + area.w * 0.5f;
  auto sucker_x = [&](int i) { return cx + static_cast<float>((i - (ns - 1) * 0.5) * x0 * ppu); };
  const float heading_top = area.y + 3 * u;
  const float top = std::round(heading_top + lh + lh * 0.5f), bottom = std::round(area.bottom() - 3 * u - lh * 0.5f);
  const int rows = std::max(0, static_cast<int>(bottom - top));
  const double dt = p.dt;
  const double steps_per_row = std::max(1e-9, sp.window_time / dt / std::max(1, rows));
  const long long n = static_cast<long long>(h.size());

  // The columns' span, clipped to the area.
  const int ax = static_cast<int>(std::lround(area.x)), aw = static_cast<int>(std::lround(area.w));
  const int bx = std::clamp(static_cast<int>(std::round(sucker_x(0) - block_w * 0.5f)), ax, ax + aw);
  const int bw = std::clamp(static_cast<int>(std::round(sucker_x(ns - 1) + block_w * 0.5f)), bx, ax + aw) - bx;
  // The cells as one opaque image of the strip's pixels, copied in one blit: a quad per cell
  // costs llvmpipe a few microseconds, and shading the strip's pixels about 2 ms a frame.
  if (n > 0 && rows > 0 && bw > 0) {
    // The image spans the columns only: beside them the panel's own fill shows, as it would
    // through the image.
    Image& img = d.scratch_image(bw, rows, pal.panel.packed());  // bottom-up: row 0 is the oldest
    const std::uint8_t* fail = h.failing().size() == h.adhesion().size() ? h.failing().data() : nullptr;
    auto column = [&](float x0c, float x1c, const std::uint8_t* data, int stride, int index, Color one, Color zero,
                      bool marks_failing) {
      const int l = std::max(0, static_cast<int>(std::round(x0c)) - bx), r = std::min(bw, static_cast<int>(std::round(x1c)) - bx);
      if (r <= l) return;
      for (int row = 0; row < rows; ++row) {
        const long long step = n - 1 - static_cast<long long>(row * steps_per_row);
        if (step < 0) break;  // older than the recording: the panel shows
        const bool on = data[step * stride + index] != 0;
        Color c = on ? one : zero;
        if (marks_failing && fail && fail[step * stride + index]) c = on ? pal.failing : pal.failing_idle;
        std::uint8_t* px = img.row(rows - 1 - row);
        for (int x = l; x < r; ++x) {
          std::uint8_t* q = px + x * 4;
          q[0] = c.r, q[1] = c.g, q[2] = c.b, q[3] = c.a;
        }
      }
    };
    for (int i = 0; i < ns; ++i)
      column(sucker_x(i) - block_w * 0.5f, sucker_x(i) + block_w * 0.5f, h.adhesion().data(), ns, i, pal.adhering, pal.idle,
             true);
    for (int k = 0; k < nk; ++k)
      column(sucker_x(k) + block_w * 0.5f + 1, sucker_x(k + 1) - block_w * 0.5f - 1, h.spring_bits().data(), h.springs(), k,
             pal.elongated, pal.compressed, false);
    d.blit(bx, static_cast<int>(top), img);
  }
  d.note(BoxKind::solid, intersect({static_cast<float>(bx), top, static_cast<float>(bw), static_cast<float>(rows)}, area),
         "strip columns");

  // Time axis on the left: how long ago each row was, labels at least two lines apart.
  const float axis_x = std::round(sucker_x(0) - block_w * 0.5f - 8 * u), tick_len = 5 * u, label_x = axis_x - 8 * u;
  const float line_w = sp.theme.line(1);
  d.rect({axis_x, top, line_w, static_cast<float>(rows)}, pal.muted_text);
  const int intervals = std::max(1, static_cast<int>(rows / (lh * 2.0f)));
  const double tick = nice_step_at_least(sp.window_time / intervals);
  auto label = [&](double ago) {
    const float y = std::round(top + static_cast<float>(ago / sp.window_time) * rows);
    d.rect({axis_x - tick_len, y, tick_len, line_w}, pal.muted_text);
    d.text_centered_y(label_x, y, ago == 0 ? "now" : format_number(ago < 10 ? "\xE2\x88\x92%g" : "\xE2\x88\x92%.0f", ago), ts,
                      pal.muted_text, Align::right);
  };
  double last = 0;
  for (double ago = 0; ago <= sp.window_time + 1e-9; ago += tick) label(last = ago);
  // The oldest row's time too, where it is a line and a half clear of the last label.
  if ((sp.window_time - last) / sp.window_time * rows >= lh * 1.5f) label(sp.window_time);
  d.note(BoxKind::solid, {axis_x - tick_len, top, tick_len + line_w, static_cast<float>(rows) + line_w}, "time axis");

  // The heading: the axis's unit above its labels, what the columns show beside it.
  const std::string unit = std::string("time ago (") + kTimeUnit + ")";
  const float unit_w = d.text_width(unit, ts);
  const float unit_x = std::max(area.x + 10 * u, label_x - unit_w);
  d.text(unit_x, heading_top, unit, ts, pal.muted_text);
  const float desc_x = std::max(static_cast<float>(bx), unit_x + unit_w + 16 * u), room = area.right() - 10 * u - desc_x;
  const char* descriptions[] = {"adhesion under each sucker, spring bits between; newest at the top",
                                "adhesion under suckers, spring bits between", "adhesion, spring bits"};
  const char* desc = descriptions[2];
  for (const char* s : descriptions)
    if (d.text_width(s, ts) <= room) {
      desc = s;
      break;
    }
  d.text(desc_x, heading_top, desc, ts, pal.muted_text);
  d.clear_clip();
}

}  // namespace crawlerlab::render
