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

void draw_training_curves(const TrainSnapshot& snap, LabUi& ui, ImVec2 size) {
  const int episodes = static_cast<int>(snap.g.size());
  const float gap = ImGui::GetStyle().ItemSpacing.x;
  const float w = std::floor((size.x - gap) * 0.5f);
  const float row_gap = ImGui::GetStyle().ItemSpacing.y;
  // G and speed taller than the rates, which only fall along their schedule.
  const float big = std::floor((size.y - row_gap) * 0.6f), small = std::floor(size.y - row_gap - big);

  CurvePlotSpec g;
  g.id = "##G";
  g.title = "G, learned value (reward units)";
  g.hover = kGExplanation;
  g.y = snap.g;
  g.x = episode_numbers(g.y.size());
  g.episodes = episodes;
  g.marks = snap.marks;
  g.value_format = "%.1f";
  curve_plot(g, ImVec2(w, big));
  probe(ui, "plot_g");

  ImGui::SameLine();
  CurvePlotSpec v;
  v.id = "##speed";
  v.title = std::string("greedy speed (") + render::kSpeedUnit + ")";
  v.hover = kSpeedExplanation;
  for (const SpeedPoint& p : snap.speed) {
    v.x.push_back(p.episode + 1);
    v.y.push_back(p.vbar);
  }
  v.episodes = episodes;
  v.marks = snap.marks;
  v.from_zero = true;
  v.value_format = "%.4f";
  curve_plot(v, ImVec2(size.x - w - gap, big));
  probe(ui, "plot_speed");

  CurvePlotSpec e;
  e.id = "##epsilon";
  e.title = "epsilon (probability)";
  e.hover = "epsilon: the probability that an agent explores (a random action) instead of acting greedily.";
  e.y = snap.epsilon;
  e.x = episode_numbers(e.y.size());
  e.episodes = episodes;
  e.marks = snap.marks;
  e.from_zero = true;
  e.mark_labels = false;  // named in the plot above; the lines and the shading say enough here
  e.value_format = "%.3f";
  curve_plot(e, ImVec2(w, small));
  probe(ui, "plot_epsilon");

  ImGui::SameLine();
  CurvePlotSpec a;
  a.id = "##alpha";
  a.title = "alpha (learning rate)";
  a.hover = "alpha: how far each Q update moves toward its new estimate.";
  a.y = snap.alpha;
  a.x = episode_numbers(a.y.size());
  a.episodes = episodes;
  a.marks = snap.marks;
  a.from_zero = true;
  a.mark_labels = false;
  a.value_format = "%.4f";
  curve_plot(a, ImVec2(size.x - w - gap, small));
  probe(ui, "plot_alpha");
}

}  // namespace crawlerlab::lab
