// The lab's training window: controls of the live run, its curves, and the greedy policy table.
#include <algorithm>
#include <cfloat>
#include <cstdio>
#include <vector>

#include "ui/lab/panel_widgets.h"
#include "ui/lab/policy_table.h"

namespace crawlerlab::lab {

namespace {

void plot(const char* label, const std::vector<double>& values, const char* overlay, ImVec2 size) {
  std::vector<float> f(values.begin(), values.end());
  ImGui::PlotLines(label, f.data(), static_cast<int>(f.size()), 0, overlay, FLT_MAX, FLT_MAX, size);
}

void policy_grid(const GreedyPolicy& p) {
  const PolicyTable t = policy_table(p);
  if (t.columns.empty()) {
    ImGui::TextWrapped("Control centres: each centre maps its %d inner spring bits to %d adhesion bits; "
                       "the table has no named states.", p.spec.suckers / std::max(1, p.spec.centers) - 1,
                       p.spec.suckers / std::max(1, p.spec.centers));
    return;
  }
  const render::Palette pal;
  const bool wide = t.columns.size() > 1;
  const ImGuiTableFlags flags = ImGuiTableFlags_Borders | ImGuiTableFlags_SizingFixedFit;
  if (!ImGui::BeginTable("greedy", static_cast<int>(t.columns.size()) + 1, flags)) return;
  ImGui::TableSetupColumn("state");
  for (const auto& c : t.columns) ImGui::TableSetupColumn(wide ? c.c_str() : "adhere?");
  ImGui::TableHeadersRow();
  for (size_t s = 0; s < t.states.size(); ++s) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(0);
    ImGui::TextUnformatted(t.states[s].c_str());
    for (size_t c = 0; c < t.columns.size(); ++c) {
      ImGui::TableSetColumnIndex(static_cast<int>(c) + 1);
      const PolicyCell cell = t.cells[s][c];
      if (cell == PolicyCell::absent) continue;
      const bool on = cell == PolicyCell::adhere;
      ImGui::TableSetBgColor(ImGuiTableBgTarget_CellBg, on ? to_imgui(pal.adhering, 200) : to_imgui(pal.idle));
      ImGui::TextUnformatted(wide ? (on ? "A" : "-") : (on ? "adhere" : "idle"));
    }
  }
  ImGui::EndTable();
}

}  // namespace

void draw_training_window(LabState& state, LabUi& ui, const ImVec2& pos, const ImVec2& size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::Begin("Training", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const bool train_mode = state.settings().controller == ControllerKind::train;
  if (!train_mode) {
    ImGui::TextWrapped("Choose 'train live' under Controller, pick an architecture, then Start: the crawler on "
                       "screen plays the current greedy policy while the learner trains on its own trajectory "
                       "in the background.");
    if (button(ui, "Train live", "goto_train")) {
      LabSettings s = state.settings();
      s.controller = ControllerKind::train;
      state.apply(s);
    }
  } else {
    const bool has_run = state.training() || !state.train_snapshot().g.empty();
    if (!state.training()) {
      if (button(ui, has_run ? "Restart" : "Start training", "train_start")) state.start_training();
    } else if (state.training_paused()) {
      if (button(ui, "Resume", "train_resume")) state.resume_training();
    } else {
      if (button(ui, "Pause", "train_pause")) state.pause_training();
    }
    ImGui::SameLine();
    ImGui::BeginDisabled(!state.training());
    if (button(ui, "Stop", "train_stop")) state.stop_training();
    ImGui::EndDisabled();
    ImGui::SameLine();
    float rate = static_cast<float>(state.episode_rate_limit());
    ImGui::PushItemWidth(140);
    if (ImGui::SliderFloat("episodes/s", &rate, 0, 60, rate == 0 ? "unlimited" : "%.0f")) state.set_episode_rate_limit(rate);
    ImGui::PopItemWidth();
    const TrainSnapshot& snap = state.train_snapshot();
    ImGui::SameLine();
    ImGui::TextDisabled("%s %d, attempt %d, %.2f M steps, %.1f M steps/s",
                        snap.phase == TrainPhase::exploration ? "exploration episode" : "episode", snap.episode,
                        snap.attempt, snap.steps / 1e6, snap.steps_per_second / 1e6);
    if (ImGui::BeginTable("train", 2, ImGuiTableFlags_SizingStretchProp)) {
      ImGui::TableNextRow();
      ImGui::TableSetColumnIndex(0);
      const float w = ImGui::GetContentRegionAvail().x;
      const float h = std::max(40.f, (ImGui::GetContentRegionAvail().y - 3 * ImGui::GetTextLineHeightWithSpacing()) / 3.f);
      char overlay[96];
      std::snprintf(overlay, sizeof overlay, "G per episode: %.4f", snap.g.empty() ? 0.0 : snap.g.back());
      plot("##G", snap.g, overlay, ImVec2(w, h * 1.3f));
      probe(ui, "plot_g");
      std::snprintf(overlay, sizeof overlay, "epsilon: %.4f", snap.epsilon.empty() ? 0.0 : snap.epsilon.back());
      plot("##eps", snap.epsilon, overlay, ImVec2(w, h * 0.8f));
      std::snprintf(overlay, sizeof overlay, "alpha: %.4f", snap.alpha.empty() ? 0.0 : snap.alpha.back());
      plot("##alpha", snap.alpha, overlay, ImVec2(w, h * 0.8f));
      ImGui::TableSetColumnIndex(1);
      ImGui::TextUnformatted("current greedy policy");
      if (snap.greedy) policy_grid(*snap.greedy);
      else ImGui::TextDisabled("(after the first episode)");
      ImGui::EndTable();
    }
  }
  ImGui::End();
}

}  // namespace crawlerlab::lab
