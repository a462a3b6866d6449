// The lab's MP4 recording of its screen, tagged with the frame rate the lab really runs at:
// frames are held back (as yuv420p, up to a memory budget) while the rate is measured, then
// the file is opened at that rate and they go first. A recording that ends within the budget
// (a scripted `ui --record --frames N`, a short clip) is encoded after the lab stopped, at
// exactly its rate and without the encoder slowing the lab; a longer one carries on live, and
// where the encoder then slows the lab the summary says how much faster the file plays.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "render/image.h"
#include "render/video_sink.h"
#include "render/yuv.h"

namespace crawlerlab::lab {

// What a finished recording holds.
struct RecordingSummary {
  std::filesystem::path path;
  long long frames = 0;
  int width = 0, height = 0;
  int tagged_fps = 0;          // the rate in the file
  double measured_fps = 0;     // frames over the wall time between the first and the last
  std::uintmax_t bytes = 0;
};

// One line for the terminal and the status line: "wrote PATH (N frames, WxH, SIZE, 9 fps: ...)".
std::string describe(const RecordingSummary& s);

class LabRecording {
 public:
  // Memory for held frames (about 80 frames of 1280x820, 40 of 1920x1080), and at least
  // this many frames held whatever their size.
  static constexpr std::size_t kHoldBytes = std::size_t{128} << 20;
  static constexpr int kMinHeldFrames = 10;
  // Drift between the tag and the whole recording's rate that the summary calls out.
  static constexpr double kRateTolerance = 0.1;

  // Records width x height frames (made even) into `path`, at most `max_fps` (the lab's pacing).
  LabRecording(std::filesystem::path path, int width, int height, int max_fps);
  ~LabRecording();
  LabRecording(const LabRecording&) = delete;
  LabRecording& operator=(const LabRecording&) = delete;

  // Adds the frame drawn at `seconds` (a steady clock); any size, cropped to the recording's.
  void push(render::Image frame, double seconds);
  // Frames pushed so far.
  long long frames() const { return frames_; }
  // Where the file goes.
  const std::filesystem::path& path() const { return path_; }
  // Encodes what is left, closes the file and says what it holds.
  RecordingSummary finish();

 private:
  void open_at_measured_rate();

  std::filesystem::path path_;
  int width_, height_, max_fps_;
  int hold_frames_;
  std::vector<render::Yuv420Image> held_;
  std::unique_ptr<render::VideoSink> sink_;
  int fps_ = 0;
  long long frames_ = 0;
  double first_ = 0, last_ = 0;
};

}  // namespace crawlerlab::lab
