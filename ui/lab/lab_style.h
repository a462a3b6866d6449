// The lab's ImGui context: DejaVu Sans (the renderer's font) at a readable size, a light theme
// matching the scenes' palette, and no imgui.ini written into the working folder. Text and
// widgets scale with the window: what reads at 720 px high reads alike on a projector.
#pragma once

#include "render/theme.h"

namespace crawlerlab::lab {

// The font size at scale 1: a window render::kReferenceHeight (720 px) high, as every picture.
inline constexpr float kBaseFontPx = 15.0f;

// The lab's scale for a window `height` pixels high on a display of `content_scale` (GLFW's;
// 1 headless): height / render::kReferenceHeight, never below the content scale (text stays as
// large as the desktop's on a small window), times the user's `font_scale` (ui --font-scale).
float lab_scale(float height, float content_scale, float font_scale);

// Owns the ImGui context for its lifetime.
class ImGuiSession {
 public:
  // Creates the context, loads the font and applies the theme at `scale` (1: kBaseFontPx).
  explicit ImGuiSession(float scale = 1.0f);
  ~ImGuiSession();
  ImGuiSession(const ImGuiSession&) = delete;
  ImGuiSession& operator=(const ImGuiSession&) = delete;

  // Rebuilds the font and the style for `scale` when the font's size in whole pixels changes;
  // returns true then, and the font texture must be uploaded again before the next frame.
  bool set_scale(float scale);
  // The scale the font and the style were built for.
  float scale() const { return scale_; }

 private:
  float scale_ = 0;
  int font_px_ = 0;
};

}  // namespace crawlerlab::lab
