// Figures as plots (the paper's Figs. 3-5 and the appendix): line plots with markers, error
// bars and reference lines; bar histograms; heat maps with a colour bar. Plain data in, pixels
// out through Draw2D, so plots share the font, palette and determinism of every other scene.
// Text, lines, markers and margins follow the theme of the plot's height (render/theme.h):
// tick labels whose text would meet are thinned, category names wrapped to their slot.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "render/colors.h"
#include "render/draw2d.h"
#include "render/image.h"
#include "render/theme.h"

namespace crawlerlab::render {

// How a series is drawn.
// faint_markers: small, pale markers (each seed of an ensemble behind its median);
// dashed_markers: a dashed line through markers (a variant beside a solid lines_markers series).
enum class SeriesStyle { lines_markers, lines, markers, dashed, bars, faint_markers, dashed_markers };

// One data series: y (and optional symmetric error) against x.
struct Series {
  std::string label;              // legend entry; empty = not in the legend
  std::vector<double> x, y, err;  // err empty or the size of y
  Color color = rgb(0x1f77b4);
  SeriesStyle style = SeriesStyle::lines_markers;
};

// A translucent area between lo and hi at each x (an interquartile range), under the series.
struct Band {
  std::vector<double> x, lo, hi;
  Color color = rgb(0x1f77b4);
};

// A 2D plot with axes, ticks, labels and a legend.
struct LinePlot {
  std::string title, x_label, y_label;
  std::vector<Series> series;
  std::vector<Band> bands;
  std::optional<double> x_min, x_max, y_min, y_max;  // unset: from the data, padded
  bool legend = true;
  std::vector<std::string> x_categories;  // names under x = 0, 1, ... instead of numeric x ticks
};

// A matrix of values shown as coloured cells (rows top to bottom), with a colour bar.
struct HeatMap {
  std::string title, x_label, y_label, colorbar_label;
  int rows = 0, cols = 0;
  std::vector<double> values;                      // rows x cols, row-major; NaN = no data (hatched grey)
  std::vector<std::string> row_labels, col_labels;  // optional tick labels
  std::optional<double> v_min, v_max;               // unset: from the data
};

// The colour of value t in [0, 1] on the project's sequential colour map (light to dark blue).
Color sequential_color(double t);
// Tick positions covering [lo, hi] with about `target` "nice" steps (1, 2, 5 x 10^k).
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// A tick label with no more digits than the step needs.
std::string tick_label(double value, double step);

// Data-to-pixel mapping of a drawn plot, for tests and overlays.
struct PlotFrame {
  Rect area;                          // the plotting area inside the axes
  double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
  Rect legend;                        // where the legend was drawn (zero size: no legend)
  Theme theme;                        // the sizes it was drawn with
  float tick_size = 0;                // the tick labels' and the legend's text size
  // Pixel x of data x.
  float px(double x) const { return area.x + static_cast<float>((x - x_min) / (x_max - x_min)) * area.w; }
  // Pixel y of data y (y grows upwards in data, downwards in pixels).
  float py(double y) const { return area.bottom() - static_cast<float>((y - y_min) / (y_max - y_min)) * area.h; }
};

// Draws `plot` into `bounds` (inside an open Draw2D frame), sized by the theme of bounds' height
// with text font_scale times larger; returns its mapping.
PlotFrame draw_line_plot(Draw2D& d, const Rect& bounds, const LinePlot& plot, const Palette& pal = {}, float font_scale = 1);
// Draws `map` into `bounds` (inside an open Draw2D frame), sized as draw_line_plot.
void draw_heat_map(Draw2D& d, const Rect& bounds, const HeatMap& map, const Palette& pal = {}, float font_scale = 1);

// Renders one plot into a width x height image (needs a current GL context).
Image render_line_plot(Draw2D& d, const LinePlot& plot, int width = 900, int height = 600, float font_scale = 1);
// Renders one heat map into a width x height image (needs a current GL context).
Image render_heat_map(Draw2D& d, const HeatMap& map, int width = 900, int height = 600, float font_scale = 1);

// The categorical colours of series (colour-blind safe), cycling.
Color series_color(int index);

}  // namespace crawlerlab::render
