#include "playback/video_spec.h"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>

#include "io/errors.h"
#include "store/config_toml.h"

namespace crawlerlab {

namespace {

PlaybackSpec parse_crawler(const toml::table& t, const std::string& where) {
  PlaybackSpec s;
  toml::table params;
  for (auto&& [key, node] : t) {
    const std::string k(key.str()), name = where + "." + k;
    if (k == "caption") s.caption = toml_value<std::string>(node, name);
    else if (k == "policy") s.policy = toml_value<std::string>(node, name);
    else if (k == "run") s.run = toml_value<std::string>(node, name);
    else if (k == "train_command") s.train_command = toml_value<std::string>(node, name);
    else if (k == "seed") s.seed = toml_value<std::uint64_t>(node, name);
    else if (k == "fail") s.failures.random_count = toml_value<int>(node, name);
    else if (k == "fail_sucker") {
      const toml::array* a = node.as_array();
      if (!a) throw InputError(name + ": expected an array of sucker indices");
      std::set<int> seen;
      for (std::size_t i = 0; i < a->size(); ++i) {
        const int sucker = toml_value<int>(*a->get(i), name);
        if (!seen.insert(sucker).second) throw InputError(name + ": " + std::to_string(sucker) + " is given twice");
        s.failures.persistent.push_back(sucker);
      }
    } else params.insert(key, node);
  }
  if (t.contains("policy") && t.contains("run")) throw InputError(where + ": give policy or run, not both");
  // As simulate's --fail and --fail-sucker: random failures or chosen ones, not both.
  if (t.contains("fail") && t.contains("fail_sucker"))
    throw InputError(where + ".fail: not with fail_sucker (random failing suckers or chosen ones)");
  apply_toml(params, s.params, where);
  if (auto err = validate(s.params); !err.empty()) throw InputError(where + ": " + err.field + ": " + err.message);
  if (auto err = validate(s.failures, s.params.suckers); !err.empty()) throw InputError(where + ": " + err);
  return s;
}

}  // namespace

void parse_size(const std::string& text, const std::string& option, int& width, int& height) {
  // Each side read whole (no wrap at 32 bits) and in 1..kMaxFrameSide.
  auto side = [&](const char* from, const char* to, int& v) {
    const auto [end, ec] = std::from_chars(from, to, v);
    return ec == std::errc() && end == to && v >= 1 && v <= kMaxFrameSide;
  };
  const std::size_t x = text.find_first_of("xX");
  if (x == std::string::npos || !side(text.data(), text.data() + x, width) ||
      !side(text.data() + x + 1, text.data() + text.size(), height))
    throw InputError(option + ": expected WIDTHxHEIGHT of integers in 1.." + std::to_string(kMaxFrameSide) +
                     ", e.g. 1280x720 (got '" + text + "')");
}

void check_video_bounds(const VideoSpec& s, const std::string& prefix, const std::string& steps_name) {
  if (s.steps_per_frame > kMaxStepsPerFrame)
    throw InputError(steps_name + ": must be in 1.." + std::to_string(kMaxStepsPerFrame) + " (got " +
                     std::to_string(s.steps_per_frame) + ")");
  const int n = static_cast<int>(s.crawlers.size());
  if (s.columns > n)
    throw InputError(prefix + "columns: " + std::to_string(s.columns) + " is more than the " + std::to_string(n) +
                     " crawler(s) (columns must be in 1..crawlers)");
  const int rows = (n + s.columns - 1) / s.columns;
  if (s.width / s.columns < kMinCellSide || s.height / rows < kMinCellSide)
    throw InputError(prefix + "columns: " + std::to_string(n) + " crawler(s) in " + std::to_string(s.columns) +
                     " column(s) leave cells of " + std::to_string(s.width / s.columns) + "x" +
                     std::to_string(s.height / rows) + " pixels in " + std::to_string(s.width) + "x" +
                     std::to_string(s.height) + " (at least " + std::to_string(kMinCellSide) + " each way)");
}

void check_run_folders(const VideoSpec& s, const std::string& prefix) {
  // Missing folders in the order crawlers first name them; a folder two crawlers play (say,
  // with and without failures) is one run to train.
  struct Missing {
    std::string run, crawlers, command;
  };
  std::vector<Missing> missing;
  for (std::size_t i = 0; i < s.crawlers.size(); ++i) {
    const PlaybackSpec& c = s.crawlers[i];
    if (c.run.empty() || std::filesystem::is_directory(c.run)) continue;
    const std::string who = "crawler[" + std::to_string(i) + "].run";
    auto it = std::find_if(missing.begin(), missing.end(), [&](const Missing& m) { return m.run == c.run; });
    if (it == missing.end()) missing.push_back({c.run, who, c.train_command});
    else {
      it->crawlers += ", " + who;
      if (it->command.empty()) it->command = c.train_command;
    }
  }
  if (missing.empty()) return;
  if (missing.size() == 1) {
    const Missing& m = missing.front();
    throw InputError(prefix + m.crawlers + ": no training run folder '" + m.run + "'" +
                     (m.command.empty() ? "" : "; create it with: " + m.command));
  }
  std::string msg = prefix + std::to_string(missing.size()) + " training run folders do not exist:";
  std::string commands, without;
  for (const Missing& m : missing) {
    msg += "\n  " + m.crawlers + ": " + m.run;
    if (m.command.empty()) without += (without.empty() ? "" : ", ") + m.run;
    // A line that ends in && continues the command: pasted whole, it stops at the first failure.
    else commands += (commands.empty() ? "" : " &&\n") + std::string("  ") + m.command;
  }
  if (!without.empty()) msg += "\nthe spec gives no train_command for " + without;
  if (!commands.empty())
    msg += std::string("\ntrain ") + (without.empty() ? "them all" : "the others") + " with this one command:\n" + commands;
  throw InputError(msg);
}

VideoSpec parse_video_spec(const std::filesystem::path& path) {
  return video_spec_from_toml(parse_toml_file(path, path.string()), path.string());
}

VideoSpec video_spec_from_toml(const toml::table& t, const std::string& source) {
  const std::string file = source + ": ";
  VideoSpec s;
  for (auto&& [key, node] : t) {
    const std::string k(key.str()), name = file + k;
    if (k == "title") s.title = toml_value<std::string>(node, name);
    else if (k == "seconds") s.seconds = toml_value<double>(node, name);
    else if (k == "fps") s.fps = toml_value<int>(node, name);
    else if (k == "size") parse_size(toml_value<std::string>(node, name), name, s.width, s.height);
    else if (k == "steps_per_frame") s.steps_per_frame = toml_value<int>(node, name);
    else if (k == "crf") s.crf = toml_value<int>(node, name);
    else if (k == "columns") s.columns = toml_value<int>(node, name);
    else if (k == "strip_time") s.strip_time = toml_value<double>(node, name);
    else if (k == "font_scale") s.font_scale = toml_value<double>(node, name);
    else if (k == "out") s.out = toml_value<std::string>(node, name);
    else if (k == "crawler") {
      const toml::array* a = node.as_array();
      if (!a || !a->is_array_of_tables()) throw InputError(name + ": expected [[crawler]] tables");
      for (std::size_t i = 0; i < a->size(); ++i)
        s.crawlers.push_back(parse_crawler(*a->get(i)->as_table(), file + "crawler[" + std::to_string(i) + "]"));
    } else {
      throw InputError(name + ": unknown field (expected title, seconds, fps, size, steps_per_frame, crf, columns, "
                              "strip_time, font_scale, out, crawler)");
    }
  }
  return s;
}

}  // namespace crawlerlab
