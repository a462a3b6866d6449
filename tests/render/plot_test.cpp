// Plots put data where their axes say, and heat maps colour cells by value.
#include "render/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "render/category_plot.h"
#include "render/png_sink.h"
#include "render/render_target.h"
#include "render_fixture.h"

namespace crawlerlab::render {
namespace {

// Draws `plot` over the whole of a w x h target; returns the image (top-down) and the frame.
Image render_plot(const LinePlot& plot, int w, int h, PlotFrame* frame) {
  auto& g = test::gl();
  RenderTarget rt(w, h);
  rt.bind();
  g.draw.begin(w, h, Palette{}.background);
  *frame = draw_line_plot(g.draw, {0, 0, static_cast<float>(w), static_cast<float>(h)}, plot);
  g.draw.end();
  return rt.read_top_down();
}

TEST(NiceTicks, CoverTheRangeWithRoundSteps) {
  EXPECT_EQ(nice_ticks(0, 1, 5), (std::vector<double>{0, 0.2, 0.4, 0.6000000000000001, 0.8, 1}));
  const auto t = nice_ticks(3.3, 28.7, 6);
  ASSERT_GE(t.size(), 4u);
  EXPECT_EQ(t.front(), 5);
  EXPECT_EQ(t[1] - t[0], 5);
  EXPECT_TRUE(nice_ticks(1, 1).empty());
  EXPECT_EQ(tick_label(0.015, 0.005), "0.015");
  EXPECT_EQ(tick_label(20, 5), "20");
}

TEST(LinePlot, MarkersLandWhereTheFrameMapsTheData) {
  LinePlot plot;
  // std::string(...) rather than a bare literal: a literal assignment here trips a false
  // GCC 12 -Wrestrict warning.
  plot.title = std::string("speed vs suckers");
  plot.x_label = std::string("Ns");
  plot.y_label = std::string("v");
  Series s;
  s.label = "hive";
  s.x = {5, 8, 12, 20};
  s.y = {0.010, 0.014, 0.016, 0.011};
  s.err = {0.001, 0.001, 0.0005, 0.002};
  s.style = SeriesStyle::markers;
  plot.series.push_back(s);
  PlotFrame f;
  const Image img = render_plot(plot, 800, 500, &f);
  for (size_t i = 0; i < s.x.size(); ++i) {
    const int x = static_cast<int>(std::floor(f.px(s.x[i]))), y = static_cast<int>(std::floor(f.py(s.y[i])));
    EXPECT_EQ(pixel(img, x, y), s.color.packed()) << "point " << i;
  }
  std::set<std::uint32_t> colours;
  for (int y = 0; y < img.height; y += 3)
    for (int x = 0; x < img.width; x += 3) colours.insert(pixel(img, x, y));
  EXPECT_GT(colours.size(), 10u);  // axes, text, markers: not blank
  write_png(test::output_dir() / "plot_line.png", img);
}

// The legend takes the corner where it hides the fewest points: top right when that corner is
// empty, elsewhere when the data fill it, and then over none of the markers.
TEST(LinePlot, TheLegendMovesOffTheDataItWouldHide) {
  auto legend_of = [](const Series& s, PlotFrame* frame) {
    LinePlot plot;
    plot.series.push_back(s);
    render_plot(plot, 600, 400, frame);
    return frame->legend;
  };
  auto inside = [](const Rect& r, float x, float y) { return x >= r.x && x <= r.right() && y >= r.y && y <= r.bottom(); };
  Series low;
  low.label = "rising late";
  low.style = SeriesStyle::markers;
  for (int i = 0; i <= 20; ++i) low.x.push_back(i), low.y.push_back(i < 15 ? 0.0 : 1.0);
  PlotFrame f;
  const Rect free_corner = legend_of(low, &f);  // the top right holds the late points
  EXPECT_GT(free_corner.w, 0);
  EXPECT_LT(free_corner.x, f.area.x + f.area.w / 2) << "the legend stayed over the points at the top right";
  for (size_t i = 0; i < low.x.size(); ++i)
    EXPECT_FALSE(inside(free_corner, f.px(low.x[i]), f.py(low.y[i]))) << "point " << i << " is under the legend";
  Series falling = low;
  for (auto& y : falling.y) y = 1.0 - y;  // now the top right is empty
  const Rect top_right = legend_of(falling, &f);
  EXPECT_GT(top_right.x, f.area.x + f.area.w / 2);
  EXPECT_LT(top_right.y, f.area.y + f.area.h / 2);
}

// A dashed series through markers shows gaps in its legend swatch, so it can be told from the
// solid series of the same colour beside it (Fig. 3b's cc and cc-hive).
TEST(LinePlot, TheLegendTellsDashedMarkersFromSolid) {
  LinePlot plot;
  Series solid;
  solid.label = "solid";
  solid.x = {0, 1};
  solid.y = {0, 0};
  Series dashed = solid;
  dashed.label = "dashed";
  dashed.style = SeriesStyle::dashed_markers;
  plot.series = {solid, dashed};
  PlotFrame f;
  const Image img = render_plot(plot, 600, 400, &f);
  ASSERT_GT(f.legend.w, 0);
  // The swatches' rows: entries are spaced a line and 4 reference pixels apart from 4 below the
  // box's top; the 24-pixel swatch starts 8 in (plot.cpp), all times the plot's scale.
  const float u = f.theme.scale, lh = (f.legend.h - 8 * u) / 2, half_w = 12 * u;
  // Columns of a swatch's half (0: left of the marker, 1: right) where the line leaves a gap.
  auto gaps = [&](int entry, int half) {
    const int y = static_cast<int>(std::floor(f.legend.y + 4 * u + lh / 2 + entry * lh));
    const int x0 = static_cast<int>(f.legend.x + 8 * u + half_w * half);
    int n = 0;
    for (int x = x0; x < x0 + static_cast<int>(half_w); ++x) {
      bool inked = false;
      for (int dy = -2; dy <= 2; ++dy) inked = inked || pixel(img, x, y + dy) == solid.color.packed();
      n += inked ? 0 : 1;
    }
    return n;
  };
  EXPECT_EQ(gaps(0, 0) + gaps(0, 1), 0) << "the solid swatch has a gap";
  EXPECT_GE(gaps(1, 0), 2) << "no gap left of the dashed swatch's marker";
  EXPECT_GE(gaps(1, 1), 2) << "no gap right of the dashed swatch's marker";
}

// Category plots name their categories on the x axis (no numbered ticks and key in the label);
// a legend is left only where groups need naming.
TEST(CategoryPlots, TheAxisNamesTheCategories) {
  const std::vector<std::string> names = {"hive", "distributed", "central"};
  const LinePlot single = category_bars("t", "v", names, {{"", {0.5, 0.9, 0.8}}});
  EXPECT_EQ(single.x_categories, names);
  EXPECT_TRUE(single.x_label.empty());
  for (const auto& s : single.series) EXPECT_TRUE(s.label.empty()) << "a legend repeats the axis";
  const LinePlot grouped = category_bars("t", "v", names, {{"first", {1, 2, 3}}, {"second", {2, 3, 4}}});
  EXPECT_EQ(grouped.x_categories, names);
  std::vector<std::string> legend;
  for (const auto& s : grouped.series)
    if (!s.label.empty()) legend.push_back(s.label);
  EXPECT_EQ(legend, (std::vector<std::string>{"first", "second"}));
  const LinePlot strips = category_strips("t", "v", names, {{{1, 2}, 1.5, 1, 2}, {{2, 3}, 2.5, 2, 3}, {{3}, 3, 3, 3}});
  EXPECT_EQ(strips.x_categories, names);
  for (const auto& s : strips.series) EXPECT_TRUE(s.label.empty());

  PlotFrame f;
  const Image img = render_plot(single, 600, 400, &f);
  EXPECT_EQ(f.legend.w, 0) << "a legend was drawn with nothing to name";
  // Each name sits centred under its category: the columns of text pixels (darker than the
  // background) below x = c span about the name's width, far more than a tick's digit.
  auto& g = test::gl();
  for (size_t c = 0; c < names.size(); ++c) {
    const int x = static_cast<int>(std::round(f.px(static_cast<double>(c))));
    int left = 1 << 20, right = -1;
    // The rows of the names, under the ticks, within the image.
    const int y0 = static_cast<int>(f.area.bottom()) + 3, y1 = std::min(img.height, y0 + static_cast<int>(f.tick_size * 1.5f));
    for (int y = y0; y < y1; ++y)
      for (int dx = -60; dx <= 60; ++dx)
        if ((pixel(img, x + dx, y) >> 24) < 160) left = std::min(left, dx), right = std::max(right, dx);
    const float width = g.draw.text_width(names[c], f.tick_size);
    EXPECT_GT(right - left, width * 0.7) << "no name under category " << c;
    EXPECT_LT(std::abs((left + right) / 2.0), 6) << "the name of category " << c << " is not centred";
  }
}

TEST(HeatMap, CellsTakeTheirValueColour) {
  auto& g = test::gl();
  HeatMap m;
  m.title = "visits";
  m.rows = 2;
  m.cols = 3;
  m.values = {0.0, 0.5, 1.0, NAN, 0.25, 0.75};
  m.row_labels = {"a", "b"};
  m.col_labels = {"x", "y", "z"};
  m.v_min = 0.0;
  m.v_max = 1.0;
  const Image img = render_heat_map(g.draw, m, 600, 400);
  std::set<std::uint32_t> colours;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) colours.insert(pixel(img, x, y));
  for (double v : {0.0, 0.5, 1.0, 0.25, 0.75}) EXPECT_TRUE(colours.count(sequential_color(v).packed())) << v;
  write_png(test::output_dir() / "plot_heat.png", img);
}

}  // namespace
}  // namespace crawlerlab::render
