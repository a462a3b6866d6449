// Small widget helpers shared by the lab's panel files (lab_panel.cpp, training_panel.cpp):
// colour conversion from the renderer's palette, and widgets that record their rectangle for
// tests (LabUi::probe). Internal to ui/lab.
#pragma once

#include <cmath>
#include <string>

#include <imgui.h>

#include "render/colors.h"
#include "ui/lab/lab_panel.h"
#include "ui/lab/lab_style.h"

namespace crawlerlab::lab {

// The lab's scale as the current font says (lab_style.h): widgets sized in pixels at scale 1
// go through px(), so that they grow with the text.
inline float ui_scale() { return ImGui::GetFontSize() / kBaseFontPx; }
inline float px(float pixels_at_scale_1) { return std::round(pixels_at_scale_1 * ui_scale()); }

// Width of the control panel on the left of the window.
inline float panel_width() { return px(390); }

inline ImU32 to_imgui(render::Color c, std::uint8_t alpha = 255) { return IM_COL32(c.r, c.g, c.b, alpha); }
inline ImVec4 to_vec4(render::Color c) { return ImVec4(c.r / 255.f, c.g / 255.f, c.b / 255.f, 1.f); }

// Records the last item's rectangle under `name` for tests.
inline void probe(LabUi& ui, const std::string& name) {
  if (!ui.probe) return;
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  (*ui.probe)[name] = ImVec4(a.x, a.y, b.x, b.y);
}

inline bool button(LabUi& ui, const char* label, const std::string& name, ImVec2 size = ImVec2(0, 0)) {
  const bool pressed = ImGui::Button(label, size);
  probe(ui, name);
  return pressed;
}

inline bool radio(LabUi& ui, const char* label, bool active, const std::string& name) {
  const bool pressed = ImGui::RadioButton(label, active);
  probe(ui, name);
  return pressed;
}

inline void help_marker(const char* text) {
  ImGui::SameLine();
  ImGui::TextDisabled("(?)");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

// Draws the training window at `pos` with `size`: open (training_pane_open), its controls,
// curves and the current greedy policy; folded, one line that offers to train.
void draw_training_window(LabState& state, LabUi& ui, const ImVec2& pos, const ImVec2& size);
// The height of the folded training window: its title bar and one row of widgets.
float folded_training_height();

}  // namespace crawlerlab::lab
