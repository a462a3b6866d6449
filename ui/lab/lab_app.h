// The lab's native frame loop, in a GLFW window or headless in an OSMesa frame: one LabFrame
// (lab_frame.h) per frame, paced, with the command line's screenshot, recording and exports.
#pragma once

#include <filesystem>
#include <string>

#include "ui/lab/lab_panel.h"
#include "ui/lab/lab_state.h"

namespace crawlerlab::lab {

struct LabRunOptions {
  int width = 1280, height = 820;    // window or frame size in pixels
  long long frames = 0;              // quit after this many frames; 0: until the window closes
  std::filesystem::path screenshot;  // if set, the last frame as a PNG
  bool headless = false;             // draw into an OSMesa frame instead of a window
  double fps = 60;                   // frame pacing (a window also waits for vsync)
  float font_scale = 1;              // text and widgets, on top of the window's scale
  bool record = false;               // record an MP4 of every frame into the export folder
  bool export_at_end = false;        // on the last frame: view PNG, kymograph PNG, policy (if learned)
};

// Runs the lab until the window closes or `frames` frames are drawn; returns the exit code.
// Throws render::GlError when no window (or OSMesa context) can be opened.
int run_lab(LabState& state, LabUi& ui, const LabRunOptions& opt);

}  // namespace crawlerlab::lab
