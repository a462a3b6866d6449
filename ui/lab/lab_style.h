// The lab's ImGui context: DejaVu Sans (the renderer's font) at a readable size, a light theme
// matching the scenes' palette, and no imgui.ini written into the working folder.
#pragma once

namespace crawlerlab::lab {

// Owns the ImGui context for its lifetime.
class ImGuiSession {
 public:
  // Creates the context, loads the font at `font_px` pixels and applies the theme.
  explicit ImGuiSession(float font_px = 15.0f);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;
};

}  // namespace crawlerlab::lab
