#include "store/policy_file.h"

#include <climits>
#include <cstdint>
#include <set>

#include "io/atomic_file.h"
#include "engine/local_state.h"
#include "store/config_toml.h"

namespace crawlerlab {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr const char* kFormat = "crawlerlab-policy";

std::string bit_word(std::uint32_t w, int bits) {
  std::string s(static_cast<size_t>(bits), '0');
  for (int j = 0; j < bits; ++j)
    if ((w >> (bits - 1 - j)) & 1u) s[static_cast<size_t>(j)] = '1';
  return s;
}

std::optional<std::uint32_t> parse_word(const std::string& s, int bits) {
  if (static_cast<int>(s.size()) != bits) return std::nullopt;
  std::uint32_t w = 0;
  for (char c : s) {
    if (c != '0' && c != '1') return std::nullopt;
    w = (w << 1) | static_cast<std::uint32_t>(c - '0');
  }
  return w;
}

json crawler_json(const CrawlerParams& p) {
  json j;
  for (auto&& [k, v] : to_toml(p)) {
    if (auto b = v.value_exact<bool>()) j[std::string(k.str())] = *b;
    else if (auto i = v.value_exact<int64_t>()) j[std::string(k.str())] = *i;
    else if (auto d = v.value<double>()) j[std::string(k.str())] = std::isinf(*d) ? json("inf") : json(*d);
  }
  return j;
}

CrawlerParams crawler_from_json(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected an object");
  toml::table t;
  for (auto& [k, v] : j.items()) {
    if (v.is_boolean()) t.insert(k, v.get<bool>());
    else if (v.is_number_integer()) t.insert(k, v.get<int64_t>());
    else if (v.is_number()) t.insert(k, v.get<double>());
    else if (v == "inf") t.insert(k, std::numeric_limits<double>::infinity());
    else throw InputError(where + "." + k + ": expected a number or boolean");
  }
  CrawlerParams p;
  apply_toml(t, p, where);
  if (auto err = validate(p); !err.empty()) throw InputError(where + "." + err.field + ": " + err.message);
  return p;
}
}  // namespace

json policy_json(const GreedyPolicy& p, std::optional<double> velocity, const CrawlerParams* crawler) {
  json j;
  j["format"] = kFormat;
  j["version"] = 1;
  j["arch"] = std::string(arch_name(p.spec.kind));
  j["suckers"] = p.spec.suckers;
  if (has_centers(p.spec.kind)) j["centers"] = p.spec.centers;
  if (velocity) j["velocity"] = *velocity;
  json tables = json::array();
  const int ns = p.spec.suckers;
  for (size_t t = 0; t < p.actions.size(); ++t) {
    json table = json::object();
    if (!has_centers(p.spec.kind)) {
      for (std::uint32_t row = 0; row < p.actions[t].size(); ++row)
        table[std::string(named_state_name(sucker_row_state(p.spec.kind, ns, static_cast<int>(t), row)))] = p.actions[t][row];
    } else {
      const int n = ns / p.spec.centers;
      for (std::uint32_t row = 0; row < p.actions[t].size(); ++row)
        table[bit_word(row, n - 1)] = bit_word(p.actions[t][row], n);
    }
    tables.push_back(std::move(table));
  }
  j["tables"] = std::move(tables);
  if (crawler) j["crawler"] = crawler_json(*crawler);
  return j;
}

// Field paths follow the file name after a colon ("f.json: tables[0]"), never glued to it.
PolicyFile parse_policy_json(const json& j, const std::string& where) {
  if (!j.is_object()) throw InputError(where + ": expected a JSON object");
  // A field this format does not have is a mistake (a typo, another program's file), not noise.
  for (const auto& [key, value] : j.items()) {
    static const std::set<std::string> kKnown = {"format", "version", "arch",     "suckers",
                                                 "centers", "velocity", "tables", "crawler"};
    if (!kKnown.count(key))
      throw InputError(where + ": " + key + ": unknown field (expected format, version, arch, suckers, centers, velocity, "
                                            "tables, crawler)");
  }
  auto field = [&](const char* name) -> const json& {
    if (!j.contains(name)) throw InputError(where + ": missing field '" + name + "'");
    return j.at(name);
  };
  if (field("format") != kFormat) throw InputError(where + ": format: expected \"" + std::string(kFormat) + "\"");
  if (field("version") != 1) throw InputError(where + ": version: only version 1 is supported");
  const json& arch = field("arch");
  const auto kind = arch.is_string() ? arch_from_name(arch.get<std::string>()) : std::nullopt;
  if (!kind) throw InputError(where + ": arch: expected one of " + joined_arch_names());
  PolicyFile f;
  GreedyPolicy& p = f.policy;
  p.spec.kind = *kind;
  // No silent truncation: get<int>() would read 4294967308 suckers as 12.
  auto int_field = [&](const char* name) {
    const json& v = field(name);
    if (!v.is_number_integer()) throw InputError(where + ": " + name + ": expected an integer");
    const bool fits = v.is_number_unsigned() ? v.get<std::uint64_t>() <= INT_MAX
                                             : v.get<std::int64_t>() >= INT_MIN && v.get<std::int64_t>() <= INT_MAX;
    if (!fits) throw InputError(where + ": " + name + ": " + v.dump() + " is out of range");
    return v.get<int>();
  };
  p.spec.suckers = int_field("suckers");
  if (has_centers(*kind)) {
    p.spec.centers = int_field("centers");
  } else {
    if (j.contains("centers"))
      throw InputError(where + ": centers: not for " + std::string(arch_name(*kind)) + " (no control centres)");
    p.spec.centers = 0;
  }
  if (auto err = validate(p.spec); !err.empty()) throw InputError(where + ": " + err.field + ": " + err.message);
  const auto shapes = table_shapes(p.spec);
  const json& tables = field("tables");
  if (!tables.is_array() || tables.size() != shapes.size())
    throw InputError(where + ": tables: expected an array of " + std::to_string(shapes.size()) + " tables for " +
                     std::string(arch_name(*kind)) + " on " + std::to_string(p.spec.suckers) + " suckers");
  const int n = has_centers(*kind) ? p.spec.suckers / p.spec.centers : 0;
  for (size_t t = 0; t < shapes.size(); ++t) {
    const std::string tw = where + ": tables[" + std::to_string(t) + "]";
    const json& table = tables[t];
    if (!table.is_object() || table.size() != shapes[t].states)
      throw InputError(tw + ": expected an object of " + std::to_string(shapes[t].states) + " states");
    std::vector<std::uint32_t> actions(shapes[t].states);
    for (std::uint32_t row = 0; row < shapes[t].states; ++row) {
      const std::string key = has_centers(*kind)
                                  ? bit_word(row, n - 1)
                                  : std::string(named_state_name(sucker_row_state(*kind, p.spec.suckers, static_cast<int>(t), row)));
      if (!table.contains(key)) throw InputError(tw + ": missing state \"" + key + "\"");
      const json& v = table.at(key);
      if (has_centers(*kind)) {
        const auto w = v.is_string() ? parse_word(v.get<std::string>(), n) : std::nullopt;
        if (!w) throw InputError(tw + ".\"" + key + "\": expected a string of " + std::to_string(n) + " bits");
        actions[row] = *w;
      } else {
        if (!v.is_number_integer() || (v != 0 && v != 1)) throw InputError(tw + ".\"" + key + "\": expected 0 or 1");
        actions[row] = v.get<std::uint32_t>();
      }
    }
    p.actions.push_back(std::move(actions));
  }
  if (j.contains("velocity")) {
    if (!j["velocity"].is_number()) throw InputError(where + ": velocity: expected a number");
    f.velocity = j["velocity"].get<double>();
  }
  if (j.contains("crawler")) {
    f.crawler = crawler_from_json(j["crawler"], where + ": crawler");
    if (f.crawler->suckers != p.spec.suckers) throw InputError(where + ": crawler.suckers: differs from suckers");
  }
  return f;
}

PolicyFile load_policy_file(const fs::path& path, const std::string& option) {
  const std::string text = read_input_file(path, option);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::exception& e) {
    // parse_error for syntax, out_of_range for a number past a double (1e400): both bad input.
    throw InputError(option + ": " + path.string() + ": not valid JSON (" + e.what() + ")");
  }
  return parse_policy_json(j, option + ": " + path.string());
}

bool is_policy_file(const std::string& arg) {
  std::error_code ec;
  return (arg.size() > 5 && arg.ends_with(".json")) || fs::is_regular_file(arg, ec);
}

}  // namespace crawlerlab
