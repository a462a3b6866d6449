// Bar charts and strip plots over named categories (e.g. one bar per learning architecture,
// paper Figs. 4b, 4d and 5a) on top of render/plot.h: the x axis names the categories.
#pragma once

#include <string>
#include <vector>

#include "render/plot.h"

namespace crawlerlab::render {

// One group of bars: a label (legend) and one value per category.
struct BarGroup {
  std::string label;
  std::vector<double> values;
};

// A plot with `categories` along x (at 0, 1, ...), one bar per group side by side in each
// category (bars 4% of the x range wide: up to about 5 categories of 2 groups). With one
// group, each category gets its own colour instead, and no legend.
LinePlot category_bars(const std::string& title, const std::string& y_label, const std::vector<std::string>& categories,
                       const std::vector<BarGroup>& groups);

// One category of a strip plot: every value (e.g. one per seed) and their quartiles.
struct Strip {
  std::vector<double> values;
  double median = 0, q1 = 0, q3 = 0;
};

// A plot with `categories` along x (at 0, 1, ...), each its own colour: a translucent box from
// q1 to q3, a line at the median and each value as a translucent dot, spread sideways so equal
// values stay visible.
LinePlot category_strips(const std::string& title, const std::string& y_label, const std::vector<std::string>& categories,
                         const std::vector<Strip>& strips);

}  // namespace crawlerlab::render
