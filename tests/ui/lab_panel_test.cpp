// The lab's panel driven through ImGui with no window (the null-backend idea: a fixed display
// size and delta time, no rendering): scripted clicks select an architecture, train a few
// episodes, play, pause training, fail a sucker by clicking it in the crawler view, and use the
// keyboard shortcuts; each step checks the resulting LabState.
#include <gtest/gtest.h>

#include <imgui.h>

#include "ui/lab/lab_panel.h"
#include "ui/lab/lab_state.h"
#include "ui/lab/lab_style.h"
#include "ui/lab/policy_table.h"

namespace crawlerlab::lab {
namespace {

class PanelDriver {
 public:
  explicit PanelDriver(LabState& state) : state_(state) {
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    ImGui::GetIO().Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // the null backend's "upload"
    ui_.probe = &rects_;
    frame();
  }

  // One frame of the lab: advance the state, draw every window.
  void frame() {
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(1280, 820);
    io.DeltaTime = 1.0f / 60.0f;
    state_.frame();
    rects_.clear();  // only the widgets of this frame
    ImGui::NewFrame();
    draw_lab_panel(state_, ui_);
    ImGui::Render();
  }
  void frames(int n) {
    for (int k = 0; k < n; ++k) frame();
  }

  // Moves the mouse to (x, y), presses and releases the left button, one frame each, then
  // draws two more frames so that what the click changed (new widgets, popups, which ImGui
  // places one frame after they appear) is laid out.
  void click_at(float x, float y) {
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = ImVec2(x, y);
    frame();
    io.MouseDown[0] = true;
    frame();
    io.MouseDown[0] = false;
    frames(3);
  }
  // Clicks the centre of the widget the panel drew under `name` last frame.
  void click(const std::string& name) {
    auto it = rects_.find(name);
    std::string keys;
    for (auto& [k, v] : rects_) keys += k + "(" + std::to_string(v.x) + "," + std::to_string(v.y) + ") ";
    ASSERT_NE(it, rects_.end()) << "no widget '" << name << "' in the last frame; have " << keys;
    const ImVec4 r = it->second;
    click_at((r.x + r.z) * 0.5f, (r.y + r.w) * 0.5f);
  }
  bool has(const std::string& name) const { return rects_.count(name) != 0; }
  void type(char c) {
    ImGui::GetIO().AddInputCharacter(static_cast<unsigned>(c));
    frame();
  }

  LabUi& ui() { return ui_; }

 private:
  LabState& state_;
  LabUi ui_;
  WidgetRects rects_;
};

TEST(LabPanel, ScriptedSessionTrainsPlaysAndFailsASucker) {
  ImGuiSession session;
  LabState state;
  PanelDriver panel(state);
  ASSERT_EQ(state.settings().controller, ControllerKind::fixed);
  EXPECT_FALSE(state.playing());

  // Select training live, with the distributed architecture.
  panel.click("controller:2");
  ASSERT_EQ(state.settings().controller, ControllerKind::train) << state.status();
  panel.click("arch:distributed");
  ASSERT_EQ(state.settings().arch, ArchKind::distributed) << state.status();
  EXPECT_FALSE(state.training());

  // Train a few episodes; the snapshot reaches the panel at frame boundaries.
  panel.click("train_start");
  ASSERT_TRUE(state.training()) << state.status();
  ASSERT_TRUE(state.wait_for_episodes(3, 30.0)) << "training did not reach 3 episodes";
  panel.frame();
  const TrainSnapshot& snap = state.train_snapshot();
  ASSERT_GE(snap.g.size(), 3u);
  EXPECT_EQ(snap.epsilon.size(), snap.g.size());
  EXPECT_GT(snap.epsilon.front(), snap.epsilon.back() - 1e-12) << "epsilon does not decrease";
  ASSERT_TRUE(snap.greedy.has_value());
  EXPECT_EQ(snap.greedy->spec.kind, ArchKind::distributed);
  EXPECT_EQ(policy_table(*snap.greedy).columns.size(), 12u);
  // The crawler on screen plays the current greedy policy.
  ASSERT_NE(state.played_policy(), nullptr);
  EXPECT_EQ(state.played_policy()->spec.kind, ArchKind::distributed);

  // Pause training: the curve stops growing; resume.
  panel.click("train_pause");
  EXPECT_TRUE(state.training_paused());
  panel.frames(2);
  const std::size_t paused_at = state.train_snapshot().g.size();
  panel.frames(10);
  EXPECT_LE(state.train_snapshot().g.size(), paused_at + 1);
  panel.click("train_resume");
  EXPECT_FALSE(state.training_paused());

  // Play: the crawler moves.
  panel.click("play");
  EXPECT_TRUE(state.playing());
  panel.frames(30);
  EXPECT_GE(state.steps_since_reset(), 30 * state.steps_per_frame());

  // Fail sucker 3 by clicking it in the crawler view.
  panel.click("click:fail");
  EXPECT_EQ(panel.ui().click_mode, ClickMode::fail);
  ImGuiIO& io = ImGui::GetIO();
  const auto& vp = panel.ui().crawler_viewport;
  io.MousePos = ImVec2(sucker_screen_x(vp, state.crawler(), 3), vp.area.y + vp.area.h * 0.5f);
  panel.frame();
  io.MousePos = ImVec2(sucker_screen_x(panel.ui().crawler_viewport, state.crawler(), 3), vp.area.y + vp.area.h * 0.5f);
  io.MouseDown[0] = true;
  panel.frame();
  io.MouseDown[0] = false;
  panel.frame();
  ASSERT_EQ(state.override_of(3), SuckerOverride::fail) << state.status();
  EXPECT_EQ(state.override_count(SuckerOverride::fail), 1);
  panel.frames(3);
  EXPECT_EQ(state.failing()[3], 1);
  const Recorder& h = state.history();
  EXPECT_EQ(h.failing()[(h.size() - 1) * static_cast<std::size_t>(h.suckers()) + 3], 1);

  // Inject random failures from the panel.
  panel.click("inject");
  EXPECT_EQ(state.random_failures(), panel.ui().failures);

  // Keyboard: space pauses, '.' steps once, 'r' resets (and gives every sucker back).
  panel.type(' ');
  EXPECT_FALSE(state.playing());
  const long long before = state.steps_since_reset();
  panel.type('.');
  EXPECT_EQ(state.steps_since_reset(), before + 1);
  panel.type('r');
  EXPECT_EQ(state.steps_since_reset(), 0);
  EXPECT_EQ(state.override_of(3), SuckerOverride::none);

  panel.click("train_stop");
  EXPECT_FALSE(state.training());
  EXPECT_GE(state.train_snapshot().g.size(), 3u) << "the curve stays shown after stopping";
}

TEST(LabPanel, FixedPolicyComboAndDynamicsRadios) {
  ImGuiSession session;
  LabState state;
  PanelDriver panel(state);
  panel.click("policy");  // opens the combo; its items appear next frame
  ASSERT_TRUE(panel.has("policy:pulse"));
  panel.click("policy:pulse");
  EXPECT_EQ(state.settings().fixed_policy, "pulse");
  EXPECT_EQ(state.controller_name(), "pulse");
  panel.click("dynamics:1");
  EXPECT_EQ(state.settings().dynamics, DynamicsKind::damped);
  EXPECT_GT(state.crawler().params().mass, 0);
  panel.click("dynamics:2");
  EXPECT_TRUE(state.crawler().params().periodic);
}

TEST(LabPanel, TrainingPaneFoldsWhenNothingTrains) {
  ImGuiSession session;
  LabState state;
  PanelDriver panel(state);
  // A fixed policy: the training window is one line, and the crawler view has the room.
  EXPECT_TRUE(panel.has("training_folded"));
  EXPECT_FALSE(panel.has("training_open"));
  EXPECT_FALSE(training_pane_open(state));
  const int folded_room = panel.ui().kymograph_room_height;
  // Train live chosen but not started: still folded, with the start button in its line.
  panel.click("controller:2");
  ASSERT_EQ(state.settings().controller, ControllerKind::train);
  EXPECT_TRUE(panel.has("training_folded"));
  ASSERT_TRUE(panel.has("train_start"));
  panel.click("train_start");
  ASSERT_TRUE(state.training()) << state.status();
  EXPECT_TRUE(panel.has("training_open"));
  EXPECT_TRUE(panel.has("plot_g") && panel.has("plot_speed") && panel.has("plot_epsilon") && panel.has("plot_alpha"));
  EXPECT_LT(panel.ui().kymograph_room_height, folded_room) << "the open pane takes its share";
  // Stopped, the curves stay; back to a fixed policy, the pane folds again.
  ASSERT_TRUE(state.wait_for_episodes(1, 30.0));
  panel.frame();
  panel.click("train_stop");
  EXPECT_TRUE(panel.has("training_open"));
  panel.click("controller:0");
  EXPECT_TRUE(panel.has("training_folded"));
  EXPECT_EQ(panel.ui().kymograph_room_height, folded_room);
}

TEST(LabPanel, ShowSwitchAndEpisodeRate) {
  ImGuiSession session;
  LabSettings s;
  s.controller = ControllerKind::train;
  s.steps_per_episode = 600;
  LabState state(s);
  PanelDriver panel(state);
  panel.click("train_start");
  ASSERT_TRUE(state.training()) << state.status();
  EXPECT_EQ(state.shown_policy(), ShownPolicy::greedy) << "the greedy policy by default";
  EXPECT_EQ(state.episode_rate_limit(), LabState::kClassEpisodeRate);
  ASSERT_TRUE(state.wait_for_episodes(1, 30.0));
  panel.click("show:exploring");
  EXPECT_EQ(state.shown_policy(), ShownPolicy::exploring);
  EXPECT_NE(state.controller_name().find("exploring"), std::string::npos) << state.controller_name();
  panel.click("show:greedy");
  EXPECT_EQ(state.shown_policy(), ShownPolicy::greedy);
  // The fastest is one click away, and the class pace one click back.
  panel.click("rate_fastest");
  EXPECT_EQ(state.episode_rate_limit(), 0.0);
  panel.click("rate_class");
  EXPECT_EQ(state.episode_rate_limit(), LabState::kClassEpisodeRate);
  panel.click("train_stop");
}

}  // namespace
}  // namespace crawlerlab::lab
