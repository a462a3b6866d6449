// The lab's ImGui widgets: the control panel (crawler, controller, playback, intervention,
// export, help), the crawler view with the kymograph beneath, and the training window. They edit
// a LabState and a LabUi and issue GL work (exports, recording) as requests that the app carries
// out after rendering; they make no GL call, so tests draw them with ImGui's null backend.
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include <imgui.h>

#include "ui/lab/lab_state.h"
#include "ui/lab/view_layout.h"

namespace crawlerlab::lab {

// What a click on a sucker in the crawler view does.
enum class ClickMode : int { adhere = 0, release = 1, fail = 2, give_back = 3 };

// Screen rectangles of named widgets in the last frame, for tests that click them.
using WidgetRects = std::map<std::string, ImVec4>;  // x0, y0, x1, y1

// GL work the panel asks for; the app clears each flag once done.
struct LabRequests {
  bool view_png = false;        // PNG of the crawler view
  bool kymograph_png = false;   // kymograph of the recent history
  bool toggle_recording = false;  // start or stop the MP4 of the window
  bool save_policy = false;     // the played learned policy, as a policy file
  bool screen_png = false;      // PNG of the whole screen (the browser's panel offers it)
  bool open_policy = false;     // the platform's file picker for a policy file (the browser)
};

// The state of the widgets that is not the lab's model.
struct LabUi {
  // From the app: the textures to show (0 in tests) and the kymograph's size (shown 1:1).
  ImTextureID crawler_texture{};
  ImTextureID kymograph_texture{};
  int kymograph_width = 0, kymograph_height = 0;

  // To the app: where the crawler view is and its camera (the texture is area.w x area.h),
  // and the room the kymograph has.
  CrawlerViewport crawler_viewport;
  int kymograph_room_width = 0, kymograph_room_height = 0;

  ClickMode click_mode = ClickMode::fail;
  int failures = 1;                     // f for "inject f random failures"
  char policy_path[512] = "";
  char out_dir[512] = "lab-out";        // where exports go
  bool recording = false;               // set by the app
  long long recorded_frames = 0;        // set by the app
  std::string last_export;              // set by the app
  LabRequests requests;
  bool show_help = false;                // the keyboard help, folded: the panel fits a 16:10 screen
  // The browser: exports are downloads (no folder to type, no MP4: libav is native) and a
  // policy file comes from the file picker or a drop. Set by the platform before the first frame.
  bool downloads = false;
  // Called with every file an export wrote (the browser hands it to the user as a download).
  std::function<void(const std::filesystem::path&)> deliver;
  float scale = 1;                      // set by the panel: the lab's scale (lab_style.h), for the views' text

  WidgetRects* probe = nullptr;         // tests: filled with the rectangles of named widgets
};

// Draws every window of the lab for this ImGui frame (between ImGui::NewFrame and ImGui::Render).
void draw_lab_panel(LabState& state, LabUi& ui);

// True when the training window is open: a live run exists (training, paused, finished or
// stopped with its curves); otherwise it folds to one line and the crawler view has the room.
bool training_pane_open(const LabState& state);

// Applies the keyboard shortcuts typed this frame (space play/pause, '.' step, 'r' reset),
// unless a text field has the keyboard. Called by draw_lab_panel.
void apply_shortcuts(LabState& state);

// The shortcuts, as (key, action) pairs, for the help panel and the README.
const std::vector<std::pair<const char*, const char*>>& shortcuts();

}  // namespace crawlerlab::lab
