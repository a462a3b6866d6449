// A described video (videos/*.toml): title, timing, size, and the crawlers shown side by side.
//
//   title = "..."            seconds = 20      fps = 30          size = "1280x720"
//   steps_per_frame = 5      crf = 20          columns = 1       strip_time = 60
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

#include "ui/playback.h"

namespace crawlerlab::cli {

struct VideoSpec {
  std::string title;
  double seconds = 10;
  int fps = 30;
  int width = 1280, height = 720;
  int steps_per_frame = 5;
  int crf = 20;
  int columns = 1;
  double strip_time = 60;       // time units in each live strip
  std::string out;
  std::vector<PlaybackSpec> crawlers;
};

// Reads a spec; throws UsageError naming the file and field for unknown fields or bad values.
VideoSpec parse_video_spec(const std::filesystem::path& path);
// The spec in a parsed TOML document read from `source` (named in messages); throws as above.
VideoSpec video_spec_from_toml(const toml::table& t, const std::string& source);

// Parses "WxH"; throws UsageError naming `option` when it is not two positive integers.
void parse_size(const std::string& text, const std::string& option, int& width, int& height);

}  // namespace crawlerlab::cli
