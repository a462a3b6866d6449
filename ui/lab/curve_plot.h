// A curve of a training run drawn with ImGui's draw list: a title with its unit and the last
// value, y ticks with labels, x ticks in episodes with the axis named, the regimes of the run
// marked (a line at each new attempt, exploration shaded), and on hover a one-line explanation
// and the value under the mouse. The panel's G, speed, epsilon and alpha plots are all one.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include <imgui.h>

#include "ui/lab/trainer_thread.h"

namespace crawlerlab::lab {

// A value axis: its range and ticks, "nice" steps (1, 2, 5 x 10^k) covering the data.
struct AxisTicks {
  double lo = 0, hi = 1;
  std::vector<double> ticks;
  double step = 1;
};

// Ticks for data in [lo, hi] with about `target` steps; the range grows to whole steps, and a
// flat or empty range gets a span around its value.
AxisTicks axis_ticks(double lo, double hi, int target);

// The title a plot shows in `room` pixels, `width` measuring a text: the whole title when it
// fits; else the title without its unit (a trailing " (...)", which the hover text still
// gives); else that cut short with "..."; "" when not even "..." fits.
std::string fit_title(const std::string& title, float room, const std::function<float(const std::string&)>& width);

// What one plot shows.
struct CurvePlotSpec {
  const char* id = "##curve";
  std::string title;                  // with its unit, e.g. "G, learned value (reward units)"
  std::string hover;                  // one line: what the curve is
  const char* value_format = "%.4g";  // the last value and the hovered one
  std::vector<double> x, y;           // episodes (1-based) and values; NaN leaves a gap
  int episodes = 0;                   // the x axis runs over 1..episodes on every plot alike
  std::span<const CurveMark> marks;   // new attempts, exploration
  bool mark_labels = true;            // name the marks ("attempt 2", "exploration"), not only draw them
  bool from_zero = false;             // the y axis starts at 0 (rates)
};

// Draws the plot as an item of `size` at the cursor; returns true when it is hovered.
bool curve_plot(const CurvePlotSpec& spec, ImVec2 size);

// x = 1..n for a per-episode series.
std::vector<double> episode_numbers(std::size_t n);

}  // namespace crawlerlab::lab
