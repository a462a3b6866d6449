// A described video (videos/*.toml): title, timing, size, and the crawlers shown side by side.
//
//   title = "..."            seconds = 20      fps = 30          size = "1280x720"
//   steps_per_frame = 5      crf = 20          columns = 1       strip_time = 60
//   font_scale = 1           text larger or smaller than the frame's size gives (0.5..4)
//   out = "out/videos/NAME.mp4"
//   [[crawler]]              one table per crawler, drawn in this order
//   caption = "..."          policy = "pulse" | "path/to/policy.json"   (or)   run = "out/runs/DIR"
//   train_command = "..."    printed when `run` is missing
//   seed = 1                 fail = 0          fail_sucker = [3]
//   suckers = 12 ...         any field of the [crawler] configuration table (store/config_toml.h)
#pragma once

#include <filesystem>
#include <string>
#include <toml++/toml.h>
#include <vector>

#include "playback/playback.h"

namespace crawlerlab {

struct VideoSpec {
  std::string title;
  double seconds = 10;
  int fps = 30;
  int width = 1280, height = 720;
  int steps_per_frame = 5;
  int crf = 20;
  int columns = 1;
  double strip_time = 60;       // time (zeta0/kappa) in each live strip
  double font_scale = 1;        // text on top of the frame's scale (checked by validate_video_spec)
  std::string out;
  std::vector<PlaybackSpec> crawlers;
};

// Reads a spec; throws InputError naming the file and field for unknown fields or bad values.
VideoSpec parse_video_spec(const std::filesystem::path& path);
// The spec in a parsed TOML document read from `source` (named in messages); throws as above.
VideoSpec video_spec_from_toml(const toml::table& t, const std::string& source);

// Checks, before any crawler is played, that every training run folder the crawlers name exists.
// Throws InputError starting with `prefix` that lists every missing folder with the crawlers
// that play it and, from their train_command fields, one shell command that trains exactly
// those runs (a user fixes them all at once rather than one failed video at a time).
void check_run_folders(const VideoSpec& s, const std::string& prefix);

// Bounds of a video: a frame side, the steps between frames (1..this: a frame is a glance,
// and 3600 s at 240 fps is already 10^9 steps), a crawler's cell side in pixels.
inline constexpr int kMaxFrameSide = 8192, kMaxStepsPerFrame = 1000, kMinCellSide = 40;

// Parses "WxH"; throws InputError naming `option` when it is not two integers in 1..kMaxFrameSide.
void parse_size(const std::string& text, const std::string& option, int& width, int& height);

// Checks what validate_video_spec (video_writer.h) leaves: steps_per_frame's upper bound, and
// columns against the crawlers and the frame (1..crawlers columns, cells of kMinCellSide
// pixels at least). Throws InputError whose message starts with `prefix`, or for the steps
// with `steps_name` (the option or the spec's field that set them).
void check_video_bounds(const VideoSpec& s, const std::string& prefix, const std::string& steps_name);

}  // namespace crawlerlab
