// The lab's training window: controls of the live run (start, pause, stop, what the crawler on
// screen shows, the episode rate), its curves (training_curves.h) and the greedy policy table;
// folded to one line while nothing trains.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "ui/lab/panel_widgets.h"
#include "ui/lab/policy_table.h"
#include "ui/lab/training_curves.h"

namespace crawlerlab::lab {

namespace {

constexpr ImGuiWindowFlags kFixed = ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse;

// Width of the greedy policy table: a state column and one column per table.
float policy_grid_width(const GreedyPolicy* p) {
  const ImGuiStyle& st = ImGui::GetStyle();
  const float state_w = ImGui::CalcTextSize("base|->").x + 2 * st.CellPadding.x;
  if (!p) return ImGui::CalcTextSize("(after the first episode)").x + st.ItemSpacing.x;
  const PolicyTable t = policy_table(*p);
  if (t.columns.empty()) return ImGui::GetFontSize() * 14;
  const bool wide = t.columns.size() > 1;
  const float col_w = ImGui::CalcTextSize(wide ? "00" : "adhere?").x + 2 * st.CellPadding.x;
  return std::max(ImGui::CalcTextSize("current greedy policy").x,
                  state_w + col_w * static_cast<float>(t.columns.size()) + st.ItemSpacing.x);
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

// Start / restart, pause / resume and stop.
void run_buttons(LabState& state, LabUi& ui) {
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
}

// What the crawler on screen plays, and how fast the run goes: a class pace by default, the
// fastest one click away.
void show_and_rate(LabState& state, LabUi& ui) {
  ImGui::SameLine(0, px(24));
  ImGui::TextUnformatted("show:");
  ImGui::SameLine();
  if (radio(ui, "greedy", state.shown_policy() == ShownPolicy::greedy, "show:greedy"))
    state.set_shown_policy(ShownPolicy::greedy);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The crawler plays what has been learned: every agent's best action.");
  ImGui::SameLine();
  if (radio(ui, "exploring", state.shown_policy() == ShownPolicy::exploring, "show:exploring"))
    state.set_shown_policy(ShownPolicy::exploring);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The crawler plays as the learner does: each agent acts at random with probability epsilon.");
  ImGui::SameLine(0, px(24));
  float rate = static_cast<float>(state.episode_rate_limit());
  ImGui::PushItemWidth(px(120));
  if (ImGui::SliderFloat("episodes/s", &rate, 0, 60, rate == 0 ? "fastest" : "%.0f")) state.set_episode_rate_limit(rate);
  probe(ui, "episode_rate");
  ImGui::PopItemWidth();
  ImGui::SameLine();
  if (state.episode_rate_limit() > 0) {
    if (button(ui, "Fastest", "rate_fastest")) state.set_episode_rate_limit(0);
  } else {
    char label[48];
    std::snprintf(label, sizeof label, "Class pace (%.0f/s)", LabState::kClassEpisodeRate);
    if (button(ui, label, "rate_class")) state.set_episode_rate_limit(LabState::kClassEpisodeRate);
  }
}

void progress_line(const LabState& state) {
  const TrainSnapshot& snap = state.train_snapshot();
  char frozen[48] = "";
  if (snap.tables > 1) std::snprintf(frozen, sizeof frozen, ", %d of %d tables converged", snap.frozen_tables, snap.tables);
  ImGui::TextDisabled("%s %d of attempt %d%s   %.2f M steps learned, %.1f M steps/s%s",
                      snap.phase == TrainPhase::exploration ? "policy exploration, episode" : "training, episode",
                      snap.episode, snap.attempt, frozen, snap.steps / 1e6, snap.steps_per_second / 1e6,
                      snap.finished ? "   (finished)" : "");
}

void folded(LabState& state, LabUi& ui) {
  if (state.settings().controller != ControllerKind::train) {
    if (button(ui, "Train live", "goto_train")) {
      LabSettings s = state.settings();
      s.controller = ControllerKind::train;
      state.apply(s);
    }
    ImGui::SameLine();
    ImGui::TextDisabled("nothing trains: the crawler plays %s", state.controller_name().c_str());
    return;
  }
  run_buttons(state, ui);
  ImGui::SameLine();
  ImGui::TextDisabled("%s, Ns = %d: the crawler will play the greedy policy as it learns",
                      std::string(arch_name(state.settings().arch)).c_str(), state.settings().suckers);
}

}  // namespace

float folded_training_height() {
  const ImGuiStyle& st = ImGui::GetStyle();
  return std::ceil(ImGui::GetFrameHeight() * 2 + st.WindowPadding.y * 2 + st.ItemSpacing.y);
}

void draw_training_window(LabState& state, LabUi& ui, const ImVec2& pos, const ImVec2& size) {
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  const bool open = training_pane_open(state);
  ImGui::Begin("Training", nullptr, kFixed | (open ? 0 : ImGuiWindowFlags_NoScrollbar));
  probe(ui, open ? "training_open" : "training_folded");
  if (!open) {
    folded(state, ui);
    ImGui::End();
    return;
  }
  run_buttons(state, ui);
  show_and_rate(state, ui);
  progress_line(state);
  const TrainSnapshot& snap = state.train_snapshot();
  const GreedyPolicy* greedy = snap.greedy ? &*snap.greedy : nullptr;
  const float grid_w = policy_grid_width(greedy);
  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float curves_w = std::max(px(200), avail.x - grid_w - ImGui::GetStyle().ItemSpacing.x * 2);
  ImGui::BeginGroup();
  draw_training_curves(snap, ui, ImVec2(curves_w, std::max(px(120), avail.y)));
  ImGui::EndGroup();
  ImGui::SameLine(0, ImGui::GetStyle().ItemSpacing.x * 2);
  ImGui::BeginGroup();
  ImGui::TextUnformatted("current greedy policy");
  if (greedy) policy_grid(*greedy);
  else ImGui::TextDisabled("(after the first episode)");
  ImGui::EndGroup();
  ImGui::End();
}

}  // namespace crawlerlab::lab
