#include "ui/lab/lab_panel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "learning/fixed_policies.h"
#include "render/colors.h"
#include "render/units.h"
#include "ui/lab/panel_widgets.h"

namespace crawlerlab::lab {

namespace {

// Of the window, under the crawler view, while the training window is open: room for the
// curves with their axes and for the greedy policy's table.
constexpr float kTrainingHeightShare = 0.42f;

// Applies edited settings at once (the crawler restarts); shows the reason when it cannot.
void apply_settings(LabState& state, const LabSettings& s) { state.apply(s); }

// ---- Control panel sections

void crawler_section(LabState& state, LabUi& ui) {
  LabSettings s = state.settings();
  bool changed = false;
  ImGui::PushItemWidth(px(170));
  changed |= ImGui::SliderInt("suckers Ns", &s.suckers, 3, 30);
  probe(ui, "suckers");
  int n = s.wavelength;
  if (ImGui::SliderInt("wavelength N", &n, 0, 40, n == 0 ? "= Ns" : "%d")) {
    s.wavelength = n;
    changed = true;
  }
  help_marker("Periodicity of the CPG wave in suckers; 0 means N = Ns (one wavelength along the crawler).");
  ImGui::PopItemWidth();
  const auto& names = dynamics_names();
  for (int d = 0; d < static_cast<int>(names.size()); ++d) {
    if (d % 2) ImGui::SameLine(px(190));
    if (radio(ui, names[static_cast<size_t>(d)], static_cast<int>(s.dynamics) == d, "dynamics:" + std::to_string(d))) {
      s.dynamics = static_cast<DynamicsKind>(d);
      changed = true;
    }
  }
  ImGui::PushItemWidth(px(170));
  if (s.dynamics == DynamicsKind::damped) {
    float m = static_cast<float>(s.mass);
    if (ImGui::SliderFloat("mass m", &m, 0.05f, 20.f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
      s.mass = m;
      changed = true;
    }
  }
  if (s.dynamics == DynamicsKind::finite_adhesion) {
    float e = static_cast<float>(s.adhesion_eps);
    if (ImGui::SliderFloat("adhesion eps", &e, 0.1f, 100.f, "%.2f", ImGuiSliderFlags_Logarithmic)) {
      s.adhesion_eps = e;
      changed = true;
    }
    help_marker("An adhering sucker has friction zeta0 (1 + eps) instead of an infinite one.");
  }
  ImGui::PopItemWidth();
  if (changed) apply_settings(state, s);
}

void controller_section(LabState& state, LabUi& ui) {
  LabSettings s = state.settings();
  bool changed = false;
  const char* kinds[] = {"fixed policy", "policy file / run", "train live"};
  for (int k = 0; k < 3; ++k) {
    if (k) ImGui::SameLine();
    if (radio(ui, kinds[k], static_cast<int>(s.controller) == k, "controller:" + std::to_string(k))) {
      s.controller = static_cast<ControllerKind>(k);
      if (s.controller == ControllerKind::file) s.policy_path = ui.policy_path;
      changed = s.controller != ControllerKind::file || !s.policy_path.empty();
      if (!changed && ui.downloads) {
        // The browser: straight to the file picker (or a file dropped on the page).
        ui.requests.open_policy = true;
        state.set_status("policy: choose a policy file, or drop one on the page");
      } else if (!changed) {
        state.set_status("policy: type a policy file or run folder, then Load");
      }
    }
  }
  ImGui::PushItemWidth(px(200));
  switch (state.settings().controller) {
    case ControllerKind::fixed: {
      if (ImGui::BeginCombo("policy", s.fixed_policy.c_str())) {
        for (auto name : fixed_policy_names()) {
          const std::string n(name);
          if (ImGui::Selectable(n.c_str(), n == s.fixed_policy)) {
            s.fixed_policy = n;
            changed = true;
          }
          probe(ui, "policy:" + n);
        }
        ImGui::EndCombo();
      }
      probe(ui, "policy");
      break;
    }
    case ControllerKind::file: {
      if (ui.downloads) {
        // The browser has no paths to type: the file picker, or a file dropped on the page.
        if (button(ui, "Open policy file...", "open_policy")) ui.requests.open_policy = true;
        ImGui::SameLine();
        ImGui::TextDisabled("%s", *ui.policy_path ? ui.policy_path : "or drop a .json on the page");
        break;
      }
      ImGui::InputText("##path", ui.policy_path, sizeof ui.policy_path);
      probe(ui, "policy_path");
      ImGui::SameLine();
      if (button(ui, "Load", "load_policy")) {
        s.policy_path = ui.policy_path;
        changed = true;
      }
      break;
    }
    case ControllerKind::train: {
      const auto& arch = arch_names();
      for (int a = 0; a < static_cast<int>(arch.size()); ++a) {
        if (a && a != 3) ImGui::SameLine();  // two rows: distributed hive cc / cc-hive central
        const std::string name(arch[static_cast<size_t>(a)]);
        if (radio(ui, name.c_str(), static_cast<int>(s.arch) == a, "arch:" + name)) {
          s.arch = static_cast<ArchKind>(a);
          changed = true;
        }
      }
      if (takes_centers(s.arch)) {
        if (ImGui::SliderInt("centres K", &s.centers, 1, s.suckers)) changed = true;
        help_marker("K must divide Ns; each centre controls Ns/K suckers.");
      }
      // The value in use: the paper's for the architecture until one is typed.
      const long long in_use = s.steps_per_episode > 0 ? s.steps_per_episode : train_params(s).steps_per_episode;
      int spe = static_cast<int>(in_use);
      if (ImGui::InputInt("steps / episode", &spe, 1000, 10000)) {
        s.steps_per_episode = std::max(0, spe);
        changed = true;
      }
      help_marker("Starts at the paper's value for the architecture (hive 6000, distributed 54000, ...); "
                  "0 goes back to it.");
      break;
    }
  }
  ImGui::PopItemWidth();
  if (changed) apply_settings(state, s);
}

void playback_section(LabState& state, LabUi& ui) {
  if (button(ui, state.playing() ? "Pause" : "Play", "play", ImVec2(px(80), 0))) state.toggle_playing();
  ImGui::SameLine();
  if (button(ui, "Step", "step", ImVec2(px(60), 0))) state.step();
  ImGui::SameLine();
  if (button(ui, "Reset", "reset", ImVec2(px(60), 0))) state.reset();
  int spf = state.steps_per_frame();
  ImGui::PushItemWidth(px(170));
  if (ImGui::SliderInt("steps / frame", &spf, 1, 2000, "%d", ImGuiSliderFlags_Logarithmic)) state.set_steps_per_frame(spf);
  probe(ui, "steps_per_frame");
  ImGui::PopItemWidth();
  char speed[96];
  std::snprintf(speed, sizeof speed, "%.0f time units of the crawler per second at 60 frames per second.",
                state.steps_per_frame() * state.crawler().params().dt * 60.0);
  help_marker(speed);
}

void intervene_section(LabState& state, LabUi& ui) {
  const char* modes[] = {"adhere", "release", "fail", "give back"};
  for (int m = 0; m < 4; ++m) {
    if (m) ImGui::SameLine();
    if (radio(ui, modes[m], static_cast<int>(ui.click_mode) == m, std::string("click:") + modes[m]))
      ui.click_mode = static_cast<ClickMode>(m);
  }
  help_marker("What a click on a sucker in the crawler view does: force it to adhere, force it to release, "
              "mark it failing (random actions), or give it back to the controller. A second click with the "
              "same choice gives it back.");
  ImGui::PushItemWidth(px(120));
  ImGui::SliderInt("##f", &ui.failures, 0, state.crawler().suckers());
  probe(ui, "failures");
  ImGui::PopItemWidth();
  ImGui::SameLine();
  char label[64];
  std::snprintf(label, sizeof label, "Inject %d random failure%s", ui.failures, ui.failures == 1 ? "" : "s");
  if (button(ui, label, "inject")) state.set_random_failures(ui.failures);
  if (button(ui, "Give all back", "clear_overrides")) {
    state.clear_overrides();
    state.set_random_failures(0);
  }
  ImGui::SameLine();
  ImGui::TextDisabled("forced %d, failing %d + %d random", state.override_count(SuckerOverride::adhere) +
                                                               state.override_count(SuckerOverride::release),
                      state.override_count(SuckerOverride::fail), state.random_failures());
}

void export_section(LabState& state, LabUi& ui) {
  if (!ui.downloads) {
    ImGui::PushItemWidth(px(250));
    ImGui::InputText("folder", ui.out_dir, sizeof ui.out_dir);
    ImGui::PopItemWidth();
  }
  if (button(ui, "View PNG", "export_view")) ui.requests.view_png = true;
  ImGui::SameLine();
  if (button(ui, "Kymograph PNG", "export_kymograph")) ui.requests.kymograph_png = true;
  ImGui::SameLine();
  if (ui.downloads) {
    if (button(ui, "Screen PNG", "export_screen")) ui.requests.screen_png = true;
  } else if (button(ui, ui.recording ? "Stop MP4" : "Record MP4", "record")) {
    ui.requests.toggle_recording = true;
  }
  ImGui::BeginDisabled(state.played_policy() == nullptr);
  if (button(ui, "Save policy", "save_policy")) ui.requests.save_policy = true;
  ImGui::EndDisabled();
  if (ui.recording) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.8f, 0.1f, 0.1f, 1), "REC %lld frames", ui.recorded_frames);
  }
  if (!ui.last_export.empty()) ImGui::TextWrapped("%s", ui.last_export.c_str());
}

void help_section() {
  for (const auto& [key, what] : shortcuts()) {
    ImGui::BulletText("%s", key);
    ImGui::SameLine(px(110));
    ImGui::TextUnformatted(what);
  }
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("Suckers: orange = anchored, grey = free, magenta x = failing. Springs: blue = compressed, "
                     "red = elongated. Click a sucker in the view to intervene.");
  ImGui::PopStyleColor();
}

void status_line(LabState& state) {
  if (state.status().empty()) return;
  ImGui::Separator();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextWrapped("%s", state.status().c_str());
  ImGui::PopStyleColor();
}

void control_panel(LabState& state, LabUi& ui, const ImVec2& display) {
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(ImVec2(panel_width(), display.y));
  ImGui::Begin("CrawlerLab", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse);
  const auto open = ImGuiTreeNodeFlags_DefaultOpen;
  if (ImGui::CollapsingHeader("Crawler", open)) crawler_section(state, ui);
  if (ImGui::CollapsingHeader("Controller", open)) controller_section(state, ui);
  if (ImGui::CollapsingHeader("Playback", open)) playback_section(state, ui);
  if (ImGui::CollapsingHeader("Intervene", open)) intervene_section(state, ui);
  if (ImGui::CollapsingHeader("Export", open)) export_section(state, ui);
  ImGui::SetNextItemOpen(ui.show_help, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Help: keyboard")) help_section();
  status_line(state);
  ImGui::End();
}

// ---- Crawler view with the kymograph beneath

void crawler_view(LabState& state, LabUi& ui, const ImVec2& display, float height) {
  const render::Palette pal;
  ImGui::SetNextWindowPos(ImVec2(panel_width(), 0));
  ImGui::SetNextWindowSize(ImVec2(display.x - panel_width(), height));
  ImGui::Begin("Crawler", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const Crawler& c = state.crawler();
  // The one speed on screen, with what it measures: the crawler scene's own read-outs are off
  // (lab_views.cpp), so no second, differently averaged speed stands beside it.
  const double v = state.recent_speed();
  const double window_t = state.recent_speed_steps() * c.params().dt;
  // Units as docs/model.md names them (render/units.h), as every picture says them.
  ImGui::TextColored(v > 0 ? to_vec4(pal.text) : to_vec4(pal.failing), "speed %+.4f %s", v, render::kSpeedUnit);
  probe(ui, "speed");
  const bool speed_hovered = ImGui::IsItemHovered();
  // Each further piece on the same line when it fits, else on the next: nothing is clipped.
  const float right_edge = ImGui::GetWindowContentRegionMax().x;
  auto same_line_if_fits = [&](const char* text) {
    const float x = ImGui::GetItemRectMax().x - ImGui::GetWindowPos().x + ImGui::GetStyle().ItemSpacing.x;
    if (x + ImGui::CalcTextSize(text).x <= right_edge) ImGui::SameLine();
  };
  char definition[96];
  std::snprintf(definition, sizeof definition, "(centre of mass over the last %.0f %s)", window_t, render::kTimeUnit);
  same_line_if_fits(definition);
  ImGui::TextDisabled("%s", definition);
  if (speed_hovered || ImGui::IsItemHovered())
    ImGui::SetTooltip("vbar = (CM now - CM %d steps ago) / (%.0f %s) / x0, with x0 = %.3g: the measure of\n"
                      "docs/model.md, \"Crawling speed\", over a window short enough to follow an intervention.",
                      state.recent_speed_steps(), window_t, render::kTimeUnit, length_scale(c.params()));
  const char* play = state.playing() ? "PLAYING" : "PAUSED";
  char right[128];
  std::snprintf(right, sizeof right, "t = %.1f   Ns = %d, N = %d   %3.0f fps", c.time(), c.suckers(),
                wavelength_of(c.params()), ImGui::GetIO().Framerate);
  same_line_if_fits((std::string(right) + "   " + play).c_str());
  ImGui::TextDisabled("%s", right);
  ImGui::SameLine();
  ImGui::TextColored(state.playing() ? ImVec4(0.1f, 0.55f, 0.2f, 1) : to_vec4(pal.muted_text), "%s", play);

  const ImVec2 avail = ImGui::GetContentRegionAvail();
  const float view_h = std::floor(std::clamp(avail.y * 0.44f, px(110), px(340)));
  const float kymo_h = std::max(40.f, avail.y - view_h - ImGui::GetStyle().ItemSpacing.y);
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const render::Rect area{std::floor(origin.x), std::floor(origin.y), std::floor(avail.x), std::floor(view_h)};
  ui.crawler_viewport = follow_crawler(c, area);
  ImGui::Image(ui.crawler_texture, ImVec2(area.w, area.h), ImVec2(0, 1), ImVec2(1, 0));
  probe(ui, "crawler_view");
  // Interventions drawn over the image: forced suckers get a tag above them.
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (int i = 0; i < c.suckers(); ++i) {
    // Failing suckers are marked by the scene itself; forced ones get a tag in the ground band.
    const SuckerOverride o = state.override_of(i);
    if (o != SuckerOverride::adhere && o != SuckerOverride::release) continue;
    const float x = sucker_screen_x(ui.crawler_viewport, c, i);
    const char* tag = o == SuckerOverride::adhere ? "held" : "freed";
    const ImVec2 ts = ImGui::CalcTextSize(tag);
    dl->AddText(ImVec2(x - ts.x * 0.5f, area.bottom() - ts.y - 4), to_imgui(pal.text), tag);
  }
  if (ImGui::IsItemHovered()) {
    const ImVec2 m = ImGui::GetIO().MousePos;
    const int i = sucker_at(ui.crawler_viewport, c, m.x, m.y);
    if (i >= 0) {
      static const char* const click_names[] = {"adhere", "release", "fail", "give back"};
      ImGui::SetTooltip("sucker %d (%s)\nclick: %s", i, override_name(state.override_of(i)),
                        click_names[static_cast<int>(ui.click_mode)]);
      if (ImGui::IsMouseClicked(ImGuiMouseButton_Left)) {
        const SuckerOverride wanted[] = {SuckerOverride::adhere, SuckerOverride::release, SuckerOverride::fail,
                                         SuckerOverride::none};
        SuckerOverride o = wanted[static_cast<int>(ui.click_mode)];
        if (state.override_of(i) == o) o = SuckerOverride::none;  // a second click gives it back
        state.set_override(i, o);
        state.set_status("sucker " + std::to_string(i) + ": " + override_name(o));
      }
    }
  }
  ui.kymograph_room_width = static_cast<int>(avail.x);
  ui.kymograph_room_height = static_cast<int>(kymo_h);
  if (ui.kymograph_width > 0) {
    ImGui::Image(ui.kymograph_texture, ImVec2(static_cast<float>(ui.kymograph_width), static_cast<float>(ui.kymograph_height)),
                 ImVec2(0, 1), ImVec2(1, 0));
  } else {
    ImGui::Dummy(ImVec2(avail.x, kymo_h));
  }
  probe(ui, "kymograph");
  ImGui::End();
}

}  // namespace

const std::vector<std::pair<const char*, const char*>>& shortcuts() {
  static const std::vector<std::pair<const char*, const char*>> keys = {
      {"space", "play / pause"}, {".", "one step"}, {"r", "reset the crawler"}};
  return keys;
}

void apply_shortcuts(LabState& state) {
  const ImGuiIO& io = ImGui::GetIO();
  if (io.WantTextInput) return;
  for (int k = 0; k < io.InputQueueCharacters.Size; ++k) {
    switch (io.InputQueueCharacters[k]) {
      case ' ': state.toggle_playing(); break;
      case '.': state.set_playing(false); state.step(); break;
      case 'r': case 'R': state.reset(); break;
      default: break;
    }
  }
}

bool training_pane_open(const LabState& state) {
  return state.settings().controller == ControllerKind::train &&
         (state.training() || !state.train_snapshot().g.empty());
}

void draw_lab_panel(LabState& state, LabUi& ui) {
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  ui.scale = ui_scale();
  apply_shortcuts(state);
  control_panel(state, ui, display);
  const float train_top = training_pane_open(state) ? std::floor(display.y * (1 - kTrainingHeightShare))
                                                    : display.y - folded_training_height();
  crawler_view(state, ui, display, train_top);
  draw_training_window(state, ui, ImVec2(panel_width(), train_top), ImVec2(display.x - panel_width(), display.y - train_top));
}

}  // namespace crawlerlab::lab
