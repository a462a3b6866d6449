// Policy files: a learned greedy policy as JSON (the format is described in README.md,
// "Policy files"). Sucker agents map named states to 0/1; control centres map state words to
// action words, both as strings of bits, first spring / first sucker first.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "engine/params.h"
#include "learning/greedy_policy.h"

namespace crawlerlab {

// A policy file's contents.
struct PolicyFile {
  GreedyPolicy policy;
  std::optional<double> velocity;         // as evaluated when it was written
  std::optional<CrawlerParams> crawler;   // the crawler it was learned on
};

// The JSON document of a policy (with its velocity and crawler when given).
nlohmann::json policy_json(const GreedyPolicy& p, std::optional<double> velocity = {},
                           const CrawlerParams* crawler = nullptr);
// Parses a policy document; throws InputError naming `where` and the offending field.
PolicyFile parse_policy_json(const nlohmann::json& j, const std::string& where);
// Reads and parses a policy file; throws InputError naming `option` and the file.
PolicyFile load_policy_file(const std::filesystem::path& path, const std::string& option);
// True when `arg` looks like a policy file path rather than a policy name (ends in .json or exists).
bool is_policy_file(const std::string& arg);

}  // namespace crawlerlab
