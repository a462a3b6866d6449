// Bar charts over named categories (see category_plot.h).
#include "render/category_plot.h"

#include <algorithm>

namespace crawlerlab::render {

LinePlot category_bars(const std::string& title, const std::string& y_label, const std::vector<std::string>& categories,
                       const std::vector<BarGroup>& groups) {
  LinePlot p;
  p.title = title;
  p.y_label = y_label;
  const double n = static_cast<double>(categories.size());
  p.x_min = -0.6;
  p.x_max = n - 0.4;
  p.y_min = 0;
  p.x_categories = categories;
  // Headroom above the tallest bar for a legend of the groups (a line per group).
  double top = 0;
  for (const auto& g : groups)
    for (double v : g.values) top = std::max(top, v);
  const double entries = groups.size() == 1 ? 0.0 : static_cast<double>(groups.size());
  if (top > 0) p.y_max = top * (1.1 + 0.07 * entries);
  if (groups.size() == 1) {
    // Plot bars are 0.8 * (x range / 20) wide for a one-point series; that is narrow but legible.
    // The axis names each bar: no legend.
    for (size_t c = 0; c < categories.size(); ++c)
      p.series.push_back({"", {static_cast<double>(c)}, {groups[0].values[c]}, {}, series_color(static_cast<int>(c)),
                          SeriesStyle::bars});
    return p;
  }
  // One single-bar series per (group, category): plot.h sizes a lone bar to 4% of the x range,
  // narrow enough for the groups to sit side by side; only a group's first bar is in the legend.
  const double width = 0.8 / static_cast<double>(groups.size());
  for (size_t g = 0; g < groups.size(); ++g)
    for (size_t c = 0; c < categories.size(); ++c)
      p.series.push_back({c == 0 ? groups[g].label : "",
                          {static_cast<double>(c) - 0.4 + width * (static_cast<double>(g) + 0.5)},
                          {groups[g].values[c]},
                          {},
                          series_color(static_cast<int>(g)),
                          SeriesStyle::bars});
  return p;
}

LinePlot category_strips(const std::string& title, const std::string& y_label, const std::vector<std::string>& categories,
                         const std::vector<Strip>& strips) {
  LinePlot p;
  p.title = title;
  p.y_label = y_label;
  p.x_min = -0.6;
  p.x_max = static_cast<double>(categories.size()) - 0.4;
  p.x_categories = categories;
  for (size_t c = 0; c < categories.size(); ++c) {
    const double x = static_cast<double>(c);
    const Color color = series_color(static_cast<int>(c));
    const Strip& s = strips[c];
    p.bands.push_back({{x - 0.3, x + 0.3}, {s.q1, s.q1}, {s.q3, s.q3}, color});
    Series dots{"", {}, s.values, {}, color.with_alpha(150), SeriesStyle::markers};
    const double n = static_cast<double>(s.values.size());
    for (size_t k = 0; k < s.values.size(); ++k) dots.x.push_back(x + 0.4 * ((static_cast<double>(k) + 0.5) / n - 0.5));
    p.series.push_back(dots);
    p.series.push_back({"", {x - 0.3, x + 0.3}, {s.median, s.median}, {}, color, SeriesStyle::lines});
  }
  return p;
}

}  // namespace crawlerlab::render
