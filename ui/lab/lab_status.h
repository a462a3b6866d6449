// The lab's state as one JSON object, for a page's <pre id="status"> that tests and scripts read
// (web/): what plays, the crawler's time, the training run's episode and greedy policy, and the
// velocity of a steps=S run once it is done.
#pragma once

#include <string>

#include <nlohmann/json_fwd.hpp>

#include "ui/lab/lab_panel.h"
#include "ui/lab/lab_state.h"
#include "ui/lab/speed_run.h"

namespace crawlerlab::lab {

// What the platform knows of its frames.
struct FrameCounters {
  long long frames = 0;      // drawn so far
  double fps = 0;            // over the last second
  double first_frame_ms = 0; // from the page's start to its first frame
  int width = 0, height = 0; // of the screen
};

// {"frames", "fps", "first_frame_ms", "width", "height", "t", "suckers", "playing", "message"
// (the lab's status line), "policy"
// (a fixed policy's name, else null), "arch" (the architecture being trained, else null),
// "episode", "attempt", "phase", "greedy_policy" (flat actions) and "greedy_name" ("pi_H" when
// it is the paper's pi_H) while training, "steps" and "sim_seconds" of a steps=S run, with
// "velocity" once it is done, "overrides" (suckers forced to adhere, to release, failing, and
// random failures), "view" (the crawler view's screen rectangle, and each sucker's x on it, so
// that a script can click one; from `ui`, when given), "widgets" (the named widgets' rectangles,
// x0 y0 x1 y1, where `ui` probes them) and "error" when the link or the lab failed.
nlohmann::json lab_status(const LabState& state, const LabUi* ui, const FrameCounters& frames, const SpeedRun* run,
                          const std::string& error);

}  // namespace crawlerlab::lab
