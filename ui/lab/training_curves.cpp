#include "ui/lab/training_curves.h"

#include <algorithm>
#include <cmath>

#include "render/units.h"
#include "ui/lab/curve_plot.h"
#include "ui/lab/greedy_speed.h"
#include "ui/lab/panel_widgets.h"

namespace crawlerlab::lab {

const char* const kGExplanation =
    "G = mean over states of max_a Q(s, a), the discounted reward the learner expects; training ends when it "
    "levels off.";
const char* const kSpeedExplanation =
    "vbar of the current greedy policy on a fresh crawler: 1000 idle steps, then 20000 greedy ones "
    "(what crawlerlab eval reports).";

namespace {

// A curve over the episodes of the run so far, its attempts and exploration marked.
CurvePlotSpec episode_curve(const char* id, std::string title, std::string hover, const TrainSnapshot& snap,
                            const char* value_format) {
  CurvePlotSpec c;
  c.id = id;
  c.title = std::move(title);
  c.hover = std::move(hover);
  c.episodes = static_cast<int>(snap.g.size());
  c.marks = snap.marks;
  c.value_format = value_format;
  return c;
}

// A rate over the episodes (epsilon, alpha): from zero, its marks named in the plots above.
CurvePlotSpec rate_curve(const char* id, const char* title, const char* hover, const std::vector<double>& y,
                         const TrainSnapshot& snap, const char* value_format) {
  CurvePlotSpec c = episode_curve(id, title, hover, snap, value_format);
  c.y = y;
  c.x = episode_numbers(y.size());
  c.from_zero = true;
  c.mark_labels = false;  // named in the plot above; the lines and the shading say enough here
  return c;
}

}  // namespace

void draw_training_curves(const TrainSnapshot& snap, LabUi& ui, ImVec2 size) {
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  const float w = std::floor((size.x - gap) * 0.5f);
  const float row_gap = ImGui::GetStyle().ItemSpacing.y;
  // G and speed taller than the rates, which only fall along their schedule.
  const float big = std::floor((size.y - row_gap) * 0.6f), small = std::floor(size.y - row_gap - big);

  CurvePlotSpec g = episode_curve("##G", "G, learned value (reward units)", kGExplanation, snap, "%.1f");
  g.y = snap.g;
  g.x = episode_numbers(g.y.size());
  curve_plot(g, ImVec2(w, big));
  probe(ui, "plot_g");

  ImGui::SameLine();
  CurvePlotSpec v = episode_curve("##speed", std::string("greedy speed (") + render::kSpeedUnit + ")", kSpeedExplanation,
                                  snap, "%.4f");
  for (const SpeedPoint& p : snap.speed) {
    v.x.push_back(p.episode + 1);
    v.y.push_back(p.vbar);
  }
  v.from_zero = true;
  curve_plot(v, ImVec2(size.x - w - gap, big));
  probe(ui, "plot_speed");

  curve_plot(rate_curve("##epsilon", "epsilon (probability)",
                        "epsilon: the probability that an agent explores (a random action) instead of acting greedily.",
                        snap.epsilon, snap, "%.3f"),
             ImVec2(w, small));
  probe(ui, "plot_epsilon");

  ImGui::SameLine();
  curve_plot(rate_curve("##alpha", "alpha (learning rate)", "alpha: how far each Q update moves toward its new estimate.",
                        snap.alpha, snap, "%.4f"),
             ImVec2(size.x - w - gap, small));
  probe(ui, "plot_alpha");
}

}  // namespace crawlerlab::lab
