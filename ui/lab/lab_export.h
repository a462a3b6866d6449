// What the lab writes on request (the panel's Export buttons, ui --export, --record): the view
// and the kymograph as PNGs, the played policy as a policy file, the screen as an MP4. Each
// file written is said on stdout ("wrote PATH (size)") and on the status line.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "render/image.h"
#include "ui/lab/lab_panel.h"
#include "ui/lab/lab_recording.h"
#include "ui/lab/lab_state.h"
#include "ui/lab/lab_views.h"

namespace crawlerlab::lab {

// "1280x800, 412 KB" for an image written to `path`.
std::string image_file_text(const std::filesystem::path& path, const render::Image& img);

// Carries out what the panel asked for this frame; failures go to the status line.
class Exporter {
 public:
  // `fatal`: a failed export ends the lab with the error (headless: nobody reads the status
  // line). `max_fps`: the lab's pacing, the most a recording is tagged with.
  Exporter(bool fatal, int max_fps) : fatal_(fatal), max_fps_(max_fps) {}
  // Handles ui.requests for a width x height screen; `read_screen` gives the frame just drawn,
  // `seconds` (a steady clock) when it was drawn.
  void run(LabState& state, LabUi& ui, LabViews& views, int width, int height,
           const std::function<render::Image()>& read_screen, double seconds);
  // Finishes a recording still running.
  void finish(LabState& state, LabUi& ui);

 private:
  void save_policy(LabState& state, LabUi& ui, const std::filesystem::path& dir);
  void stop(LabState& state, LabUi& ui);

  bool fatal_;
  int max_fps_;
  std::unique_ptr<LabRecording> recording_;
};

}  // namespace crawlerlab::lab
