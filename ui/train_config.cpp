#include "ui/train_config.h"

#include "ui/cli.h"
#include "ui/config.h"

namespace crawlerlab::cli {

namespace {
// One row per field: its TOML name and a pointer to it, so reading and writing stay in step.
struct Fields {
  std::vector<std::pair<std::string, double TrainParams::*>> reals;
  std::vector<std::pair<std::string, int TrainParams::*>> ints;
  std::vector<std::pair<std::string, long long TrainParams::*>> longs;
};

const Fields& fields() {
  static const Fields f = {
      {{"gamma", &TrainParams::gamma},
       {"epsilon_start", &TrainParams::epsilon_start},
       {"epsilon_end", &TrainParams::epsilon_end},
       {"alpha_start", &TrainParams::alpha_start},
       {"alpha_end", &TrainParams::alpha_end},
       {"plateau_threshold", &TrainParams::plateau_threshold},
       {"exploration_alpha", &TrainParams::exploration_alpha},
       {"exploration_epsilon", &TrainParams::exploration_epsilon},
       {"max_table_gb", &TrainParams::max_table_gb},
       {"checkpoint_seconds", &TrainParams::checkpoint_seconds}},
      {{"schedule_episodes", &TrainParams::schedule_episodes},
       {"max_episodes", &TrainParams::max_episodes},
       {"max_attempts", &TrainParams::max_attempts},
       {"plateau_start", &TrainParams::plateau_start},
       {"plateau_window", &TrainParams::plateau_window},
       {"plateau_decimals", &TrainParams::plateau_decimals},
       {"exploration_episodes", &TrainParams::exploration_episodes},
       {"best_count", &TrainParams::best_count}},
      {{"steps_per_episode", &TrainParams::steps_per_episode},
       {"retry_extra_steps", &TrainParams::retry_extra_steps},
       {"exploration_steps", &TrainParams::exploration_steps},
       {"eval_steps", &TrainParams::eval_steps}},
  };
  return f;
}
}  // namespace

toml::table to_toml(const TrainParams& p) {
  toml::table t{{"arch", std::string(arch_name(p.arch.kind))},
                {"centers", p.arch.centers},
                {"seed", static_cast<int64_t>(p.seed)}};
  for (auto& [k, m] : fields().reals) t.insert(k, p.*m);
  for (auto& [k, m] : fields().ints) t.insert(k, p.*m);
  for (auto& [k, m] : fields().longs) t.insert(k, static_cast<int64_t>(p.*m));
  return t;
}

void apply_toml(const toml::table& t, TrainParams& p, const std::string& where) {
  for (auto&& [key, node] : t) {
    const std::string k(key.str()), name = where + "." + k;
    auto integer = [&]() -> int64_t {
      if (auto v = node.value_exact<int64_t>()) return *v;
      throw UsageError(name + ": expected an integer");
    };
    auto real = [&]() -> double {
      if (auto v = node.value<double>()) return *v;
      throw UsageError(name + ": expected a number");
    };
    bool found = false;
    if (k == "arch") {
      const auto s = node.value_exact<std::string>();
      const auto kind = s ? arch_from_name(*s) : std::nullopt;
      if (!kind) throw UsageError(name + ": expected one of distributed, hive, cc, cc-hive, central");
      p.arch.kind = *kind;
      found = true;
    } else if (k == "centers") {
      p.arch.centers = static_cast<int>(integer());
      found = true;
    } else if (k == "seed") {
      const int64_t v = integer();
      if (v < 0) throw UsageError(name + ": expected an integer >= 0");
      p.seed = static_cast<std::uint64_t>(v);
      found = true;
    }
    for (auto& [f, m] : fields().reals)
      if (k == f) p.*m = real(), found = true;
    for (auto& [f, m] : fields().ints)
      if (k == f) {
        const int64_t v = integer();
        if (v < INT32_MIN || v > INT32_MAX) throw UsageError(name + ": out of range");
        p.*m = static_cast<int>(v), found = true;
      }
    for (auto& [f, m] : fields().longs)
      if (k == f) p.*m = integer(), found = true;
    if (!found) throw UsageError(name + ": unknown field");
  }
}

toml::table train_config_document(const TrainParams& p) {
  return toml::table{{"command", "train"}, {"crawler", to_toml(p.crawler)}, {"training", to_toml(p)}};
}

void apply_train_document(const toml::table& doc, TrainParams& p, const std::string& where) {
  for (auto&& [key, node] : doc) {
    const std::string k(key.str());
    if (k == "command") {
      if (node.value_exact<std::string>() != "train") throw UsageError(where + ": command: expected \"train\"");
    } else if (k == "crawler" || k == "training") {
      const toml::table* t = node.as_table();
      if (!t) throw UsageError(where + ": [" + k + "] must be a table");
      if (k == "crawler") apply_toml(*t, p.crawler, "crawler");
      else apply_toml(*t, p, "training");
    } else {
      throw UsageError(where + ": " + k + ": unknown table (expected [crawler] and [training])");
    }
  }
}

std::vector<std::string> train_field_names() {
  std::vector<std::string> r;
  for (auto& [f, _] : fields().reals) r.push_back(f);
  for (auto& [f, _] : fields().ints) r.push_back(f);
  for (auto& [f, _] : fields().longs) r.push_back(f);
  return r;
}

void apply_override(TrainParams& p, const std::string& field, const std::string& value, const std::string& option) {
  toml::table t;
  try {
    // The value is read as a TOML value, so numbers mean the same on the command line and in files.
    t = toml::parse("v = " + value);
  } catch (const toml::parse_error&) {
    throw UsageError(option + ": expected a number, got '" + value + "'");
  }
  toml::table one;
  one.insert(field, *t.get("v"));
  try {
    apply_toml(one, p, "training");
  } catch (const UsageError& e) {
    const std::string msg = e.what();
    throw UsageError(option + msg.substr(msg.find(':')));
  }
}

const std::map<std::string, std::string>& train_options() {
  static const std::map<std::string, std::string> m = [] {
    std::map<std::string, std::string> r = crawler_options();
    r["centers"] = "--centers";
    r["suckers"] = "--suckers";
    for (auto& [f, _] : fields().reals) r[f] = "--" + f;
    for (auto& [f, _] : fields().ints) r[f] = "--" + f;
    for (auto& [f, _] : fields().longs) r[f] = "--" + f;
    for (auto& [k, v] : r)
      for (auto& c : v)
        if (c == '_') c = '-';
    return r;
  }();
  return m;
}

}  // namespace crawlerlab::cli
