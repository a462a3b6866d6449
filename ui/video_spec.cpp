#include "ui/video_spec.h"

#include <cstdio>

#include "ui/cli.h"
#include "store/config_toml.h"

namespace crawlerlab::cli {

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
      if (!a) throw UsageError(name + ": expected an array of sucker indices");
      for (std::size_t i = 0; i < a->size(); ++i) s.failures.persistent.push_back(toml_value<int>(*a->get(i), name));
    } else params.insert(key, node);
  }
  if (t.contains("policy") && t.contains("run")) throw UsageError(where + ": give policy or run, not both");
  apply_toml(params, s.params, where);
  if (auto err = validate(s.params); !err.empty()) throw UsageError(where + ": " + err.field + ": " + err.message);
  if (auto err = validate(s.failures, s.params.suckers); !err.empty()) throw UsageError(where + ": " + err);
  return s;
}

}  // namespace

void parse_size(const std::string& text, const std::string& option, int& width, int& height) {
  int w = 0, h = 0;
  char x = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &extra) != 3 || (x != 'x' && x != 'X') || w <= 0 || h <= 0)
    throw UsageError(option + ": expected WIDTHxHEIGHT, e.g. 1280x720 (got '" + text + "')");
  width = w;
  height = h;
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
    else if (k == "out") s.out = toml_value<std::string>(node, name);
    else if (k == "crawler") {
      const toml::array* a = node.as_array();
      if (!a || !a->is_array_of_tables()) throw UsageError(name + ": expected [[crawler]] tables");
      for (std::size_t i = 0; i < a->size(); ++i)
        s.crawlers.push_back(parse_crawler(*a->get(i)->as_table(), file + "crawler[" + std::to_string(i) + "]"));
    } else {
      throw UsageError(name + ": unknown field (expected title, seconds, fps, size, steps_per_frame, crf, columns, "
                              "strip_time, out, crawler)");
    }
  }
  return s;
}

}  // namespace crawlerlab::cli
