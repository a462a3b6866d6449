#include "render/crawler_legend.h"

#include <cmath>
#include <string>
#include <vector>

namespace crawlerlab::render {

namespace {

enum class Swatch { anchored, idle, failing, compressed, elongated, rest_length, center_of_mass, head_line };

struct Item {
  Swatch swatch;
  const char* label;
};

std::vector<Item> items_of(const CrawlerLegend& l) {
  std::vector<Item> items = {{Swatch::anchored, "sucker anchored"}, {Swatch::idle, "sucker idle"}};
  if (l.failing) items.push_back({Swatch::failing, "failing sucker (random actions)"});
  items.push_back({Swatch::compressed, "spring compressed (bit 0)"});
  items.push_back({Swatch::elongated, "spring elongated (bit 1)"});
  items.push_back({Swatch::rest_length, "CPG rest length"});
  items.push_back({Swatch::center_of_mass, "centre of mass (CM)"});
  if (l.head_line) items.push_back({Swatch::head_line, "head at the first frame"});
  return items;
}

float text_size_of(const CrawlerLegend& l) { return l.text_size > 0 ? l.text_size : l.theme.text(kLabelText); }

// The rows: each a list of item indices, and its width.
struct Row {
  std::vector<std::size_t> items;
  float width = 0;
};

struct Metrics {
  float ts, box, label_gap, item_gap, row_h;
};

Metrics metrics_of(const Draw2D& d, const CrawlerLegend& l) {
  const float ts = text_size_of(l);
  return {ts, std::round(ts * 0.9f), std::round(ts * 0.4f), std::round(ts * 1.4f), std::round(d.line_height(ts) * 1.5f)};
}

std::vector<Row> rows_of(const Draw2D& d, float width, const std::vector<Item>& items, const Metrics& m) {
  std::vector<Row> rows(1);
  for (std::size_t i = 0; i < items.size(); ++i) {
    const float w = m.box + m.label_gap + d.text_width(items[i].label, m.ts);
    Row& r = rows.back();
    if (!r.items.empty() && r.width + m.item_gap + w > width) rows.emplace_back();
    Row& row = rows.back();
    row.width += (row.items.empty() ? 0 : m.item_gap) + w;
    row.items.push_back(i);
  }
  return rows;
}

void draw_swatch(Draw2D& d, Swatch s, float x, float y, float box, const CrawlerLegend& l) {
  const Palette& pal = l.palette;
  const float edge = std::max(1.0f, l.theme.px(1.5f));
  const Rect r{x, y, box, box};
  switch (s) {
    case Swatch::anchored:
      d.rect(r, pal.adhering);
      d.rect_outline(r, edge, mix(pal.adhering, pal.text, 0.45));
      break;
    case Swatch::idle:
      d.rect(r, pal.idle);
      d.rect_outline(r, edge, pal.idle_edge);
      break;
    case Swatch::failing:
      d.rect(r, pal.failing_idle);
      d.rect_outline(r, edge, pal.failing);
      d.line(r.x, r.y, r.right(), r.bottom(), edge, pal.failing);
      d.line(r.x, r.bottom(), r.right(), r.y, edge, pal.failing);
      break;
    case Swatch::compressed:
    case Swatch::elongated: {
      const float h = std::round(box * 0.45f);
      d.rect({x, std::round(y + (box - h) * 0.5f), box, h}, s == Swatch::compressed ? pal.compressed : pal.elongated);
      break;
    }
    case Swatch::rest_length: {
      const Color g = pal.muted_text.with_alpha(160);
      const float bar = l.theme.line(2), mid = std::round(y + box * 0.5f);
      d.rect({x, mid, box, bar}, g);
      d.rect({x, mid - box * 0.3f, edge, box * 0.7f}, g);
      d.rect({x + box - edge, mid - box * 0.3f, edge, box * 0.7f}, g);
      break;
    }
    case Swatch::center_of_mass:
      d.triangle(x, y + box * 0.1f, x + box, y + box * 0.1f, x + box * 0.5f, y + box * 0.9f, pal.center_of_mass);
      break;
    case Swatch::head_line: {
      const float w = l.theme.line(2), cx = std::round(x + box * 0.5f);
      for (float t = 0; t < box; t += box / 3) d.rect({cx, y + t, w, box / 6}, pal.head_line);
      break;
    }
  }
}

}  // namespace

float crawler_legend_height(const Draw2D& d, float width, const CrawlerLegend& l) {
  const Metrics m = metrics_of(d, l);
  return static_cast<float>(rows_of(d, width, items_of(l), m).size()) * m.row_h;
}

void draw_crawler_legend(Draw2D& d, const Rect& area, const CrawlerLegend& l) {
  const Metrics m = metrics_of(d, l);
  const std::vector<Item> items = items_of(l);
  const std::vector<Row> rows = rows_of(d, area.w, items, m);
  const float top = std::round(area.y + (area.h - m.row_h * static_cast<float>(rows.size())) * 0.5f);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    float x = std::round(area.x + (area.w - rows[r].width) * 0.5f);
    const float cy = top + m.row_h * (static_cast<float>(r) + 0.5f), y = std::round(cy - m.box * 0.5f);
    for (std::size_t i : rows[r].items) {
      const std::string group = "legend " + std::to_string(i);
      draw_swatch(d, items[i].swatch, x, y, m.box, l);
      d.note(BoxKind::mark, {x, y, m.box, m.box}, items[i].label, group);
      x += m.box + m.label_gap;
      d.set_layout_group(group);
      x += d.text_centered_y(x, cy, items[i].label, m.ts, l.palette.text) + m.item_gap;
      d.set_layout_group({});
    }
  }
}

}  // namespace crawlerlab::render
