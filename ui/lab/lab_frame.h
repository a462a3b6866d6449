// One frame of the lab, the same on every platform: advance the lab, scale text and widgets to
// the screen (lab_style.h), draw the panel, render the scenes into their textures, draw ImGui,
// carry out the panel's export requests. The native loop (lab_app.h) and the browser's main loop
// (web/) each call draw() once per frame with their own screen and input.
#pragma once

#include <functional>

#include "render/colors.h"
#include "render/image.h"
#include "render/imgui_renderer.h"
#include "ui/lab/lab_export.h"
#include "ui/lab/lab_panel.h"
#include "ui/lab/lab_state.h"
#include "ui/lab/lab_style.h"
#include "ui/lab/lab_views.h"

namespace crawlerlab::lab {

// The frame drawn on screen: a window's back buffer, a canvas or the headless target.
struct Screen {
  std::function<void()> bind;                // binds it for drawing
  std::function<render::Image()> read;       // reads the frame just drawn, top-down
  int width = 0, height = 0;                 // in pixels
  float content_scale = 1;                   // the display's scale under it (1 headless)
};

// Where a frame's input comes from: a window's platform backend, or none (headless: the
// display size and the real frame time are set here).
struct FrameInput {
  std::function<void()> imgui_new_frame;     // feeds ImGui the display size, time and input
};

class LabFrame {
 public:
  // Draws `state` with `ui` in the current GL context; the ImGui `session` must outlive it.
  // `fatal_exports`: a failed export ends the lab (headless); `fps`: the pacing, for recordings.
  LabFrame(LabState& state, LabUi& ui, ImGuiSession& session, float font_scale, bool fatal_exports, double fps);

  // Draws one frame into `screen`; `seconds` is a steady clock, for the frame time and recordings.
  void draw(Screen& screen, const FrameInput& input, double seconds);
  // Frames drawn so far.
  long long frames() const { return frames_; }
  // Finishes what an export left running (a recording).
  void finish() { exporter_.finish(state_, ui_); }

 private:
  LabState& state_;
  LabUi& ui_;
  ImGuiSession& session_;
  float font_scale_;
  double fps_;
  render::ImGuiRenderer renderer_;
  LabViews views_;
  Exporter exporter_;
  const render::Palette pal_;
  long long frames_ = 0;
  double previous_ = 0;
};

}  // namespace crawlerlab::lab
