// What summary.json says of a completed run: one schema for every writer (train, sweep,
// reproduce) and reader. The plain fields are described once, in run_summary.cpp's table, from
// which both directions of the JSON follow; the derived ones (converged, phases, q_tables) are
// written beside them.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <limits>
#include <string>
#include <vector>

#include "learning/trainer.h"

namespace crawlerlab {

// What one Q table of a run holds at its end (summary.json's "q_tables").
struct TableSummary {
  std::uint32_t states = 0, actions = 0;
  bool keyed = false;
  std::uint32_t rows_visited = 0;  // keyed: rows live in the final attempt
  std::uint32_t rows_held = 0;     // rows in memory (keyed: visited in any attempt)
  double bytes_held = 0;
};

struct RunSummary {
  std::string arch;
  int suckers = 0, centers = 0;
  std::uint64_t seed = 0;
  int converged_episode = -1;  // -1 (null in the file): no attempt reached a plateau
  int attempts = 1;
  long long steps_per_episode = 0, final_steps_per_episode = 0;
  int stored_policies = 0, unique_policies = 0;
  int best_policy_id = 0, best_multiplicity = 0;
  double best_velocity = 0;
  int most_frequent_policy_id = 0, most_frequent_multiplicity = 0;
  double most_frequent_velocity = 0;
  int best_half_count = 0;
  double best_half_mean = 0, best_half_std = 0;
  long long learning_steps = 0;
  double learning_seconds = 0, eval_seconds = 0, steps_per_second = 0, wall_seconds = 0;
  // The phases (summary.json's "phases"): training = learning minus exploration.
  long long exploration_steps = 0;
  double exploration_seconds = 0;
  long long peak_rss_bytes = 0;  // 0 in summaries written before these were recorded
  // The greedy policy training ended with (training_policy.json) and its speed, and the first
  // exploration episode that played below half of it (-1: none); NaN and -1 in summaries
  // written before they were recorded.
  double training_policy_velocity = std::numeric_limits<double>::quiet_NaN();
  int collapse_episode = -1;
  std::vector<TableSummary> tables;  // empty in summaries written before they were recorded
};

// The summary of a finished trainer.
RunSummary summarize(const Trainer& t, double wall_seconds);
// summary.json's document, and back; from_json throws InputError naming `where`.
nlohmann::json to_json(const RunSummary& s);
RunSummary summary_from_json(const nlohmann::json& j, const std::string& where);

}  // namespace crawlerlab
