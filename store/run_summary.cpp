#include "store/run_summary.h"

#include <algorithm>
#include <cmath>
#include <variant>

#include "io/errors.h"
#include "learning/policy_set.h"

namespace crawlerlab {

namespace {

// The plain fields of summary.json: its key and the member that holds it. to_json writes each
// as it is, summary_from_json reads each back; a field added here is in both.
using SummaryMember = std::variant<std::string RunSummary::*, int RunSummary::*, std::uint64_t RunSummary::*,
                                   long long RunSummary::*, double RunSummary::*>;
struct SummaryField {
  const char* key;
  SummaryMember member;
};
const SummaryField kSummaryFields[] = {
    {"arch", &RunSummary::arch},
    {"suckers", &RunSummary::suckers},
    {"centers", &RunSummary::centers},
    {"seed", &RunSummary::seed},
    {"attempts", &RunSummary::attempts},
    {"steps_per_episode", &RunSummary::steps_per_episode},
    {"final_steps_per_episode", &RunSummary::final_steps_per_episode},
    {"stored_policies", &RunSummary::stored_policies},
    {"unique_policies", &RunSummary::unique_policies},
    {"best_policy_id", &RunSummary::best_policy_id},
    {"best_velocity", &RunSummary::best_velocity},
    {"best_multiplicity", &RunSummary::best_multiplicity},
    {"most_frequent_policy_id", &RunSummary::most_frequent_policy_id},
    {"most_frequent_multiplicity", &RunSummary::most_frequent_multiplicity},
    {"most_frequent_velocity", &RunSummary::most_frequent_velocity},
    {"best_half_count", &RunSummary::best_half_count},
    {"best_half_mean", &RunSummary::best_half_mean},
    {"best_half_std", &RunSummary::best_half_std},
    {"learning_steps", &RunSummary::learning_steps},
    {"learning_seconds", &RunSummary::learning_seconds},
    {"eval_seconds", &RunSummary::eval_seconds},
    {"steps_per_second", &RunSummary::steps_per_second},
    {"wall_seconds", &RunSummary::wall_seconds},
};

// The fields of one entry of "q_tables", likewise.
using TableMember = std::variant<std::uint32_t TableSummary::*, bool TableSummary::*, double TableSummary::*>;
struct TableField {
  const char* key;
  TableMember member;
};
const TableField kTableFields[] = {
    {"states", &TableSummary::states},       {"actions", &TableSummary::actions},
    {"keyed", &TableSummary::keyed},         {"rows_held", &TableSummary::rows_held},
    {"bytes_held", &TableSummary::bytes_held},
};

}  // namespace

RunSummary summarize(const Trainer& t, double wall_seconds) {
  const TrainParams& p = t.params();
  const PolicySet& set = t.policies();
  const auto& ps = set.policies();
  const int best = set.best(), frequent = set.most_frequent();
  const BestStats stats = best_stats(set, p.best_count);
  RunSummary s;
  s.arch = std::string(arch_name(p.arch));
  s.suckers = p.crawler.suckers;
  s.centers = p.centers;
  s.seed = p.seed;
  s.converged_episode = t.converged_episode() > 0 ? t.converged_episode() : -1;
  s.attempts = t.attempts();
  s.steps_per_episode = t.curve().empty() ? 0 : t.curve().front().steps;
  for (const auto& r : t.curve())
    if (r.phase == TrainPhase::training) s.final_steps_per_episode = r.steps;
  s.stored_policies = set.total();
  s.unique_policies = static_cast<int>(ps.size());
  s.best_policy_id = best;
  s.best_velocity = ps[static_cast<size_t>(best)].velocity;
  s.best_multiplicity = ps[static_cast<size_t>(best)].multiplicity;
  s.most_frequent_policy_id = frequent;
  s.most_frequent_multiplicity = ps[static_cast<size_t>(frequent)].multiplicity;
  s.most_frequent_velocity = ps[static_cast<size_t>(frequent)].velocity;
  s.best_half_count = stats.count;
  s.best_half_mean = stats.mean;
  s.best_half_std = stats.std;
  s.learning_steps = t.learning_steps();
  s.learning_seconds = t.learning_seconds();
  s.eval_seconds = t.eval_seconds();
  s.steps_per_second = s.learning_seconds > 0 ? static_cast<double>(s.learning_steps) / s.learning_seconds : 0.0;
  s.wall_seconds = wall_seconds;
  s.exploration_steps = t.exploration_steps();
  s.exploration_seconds = t.exploration_seconds();
  s.peak_rss_bytes = t.peak_rss_bytes();
  if (const StoredPolicy* trained = t.training_policy()) s.training_policy_velocity = trained->velocity;
  s.collapse_episode = t.collapse_episode();
  for (const auto& q : t.learner().tables()) {
    TableSummary ts;
    ts.states = q.states();
    ts.actions = q.actions();
    ts.keyed = q.keyed();
    if (q.keyed())
      for (auto r : q.resident_rows()) ts.rows_visited += q.live(r) ? 1 : 0;
    ts.rows_held = q.resident_row_count();
    ts.bytes_held = q.bytes_held();
    s.tables.push_back(ts);
  }
  return s;
}

nlohmann::json to_json(const RunSummary& s) {
  nlohmann::json j;
  for (const auto& f : kSummaryFields) std::visit([&](auto m) { j[f.key] = s.*m; }, f.member);
  j["converged"] = s.converged_episode > 0;
  j["converged_episode"] = s.converged_episode > 0 ? nlohmann::json(s.converged_episode) : nlohmann::json(nullptr);
  // Speed of each phase: learning steps per second while training and while exploring, and
  // the final evaluation of the unique policies.
  const auto rate = [](double n, double seconds) { return seconds > 0 ? n / seconds : 0.0; };
  const long long training_steps = s.learning_steps - s.exploration_steps;
  const double training_seconds = std::max(0.0, s.learning_seconds - s.exploration_seconds);
  j["phases"] = {
      {"training", {{"steps", training_steps}, {"seconds", training_seconds},
                    {"steps_per_second", rate(static_cast<double>(training_steps), training_seconds)}}},
      {"exploration", {{"steps", s.exploration_steps}, {"seconds", s.exploration_seconds},
                       {"steps_per_second", rate(static_cast<double>(s.exploration_steps), s.exploration_seconds)}}},
      {"evaluation", {{"policies", s.unique_policies}, {"seconds", s.eval_seconds},
                      {"policies_per_second", rate(s.unique_policies, s.eval_seconds)}}}};
  j["peak_rss_bytes"] = s.peak_rss_bytes;
  // What training learned, apart from what exploration stored (null where not recorded).
  j["training_policy_velocity"] = std::isnan(s.training_policy_velocity) ? nlohmann::json(nullptr) : nlohmann::json(s.training_policy_velocity);
  j["collapse_episode"] = s.collapse_episode > 0 ? nlohmann::json(s.collapse_episode) : nlohmann::json(nullptr);
  // Per Q table: its shape, and the rows it holds (a keyed table: those visited in any attempt;
  // rows_visited: in the final one, null for a dense table, which holds every row).
  nlohmann::json tables = nlohmann::json::array();
  for (const auto& t : s.tables) {
    nlohmann::json e;
    for (const auto& f : kTableFields) std::visit([&](auto m) { e[f.key] = t.*m; }, f.member);
    e["rows_visited"] = t.keyed ? nlohmann::json(t.rows_visited) : nlohmann::json(nullptr);
    tables.push_back(std::move(e));
  }
  j["q_tables"] = tables;
  return j;
}

RunSummary summary_from_json(const nlohmann::json& j, const std::string& where) {
  RunSummary s;
  try {
    for (const auto& f : kSummaryFields)
      std::visit([&](auto m) { s.*m = j.at(f.key).get<std::remove_reference_t<decltype(s.*m)>>(); }, f.member);
    s.converged_episode = j.at("converged_episode").is_null() ? -1 : j.at("converged_episode").get<int>();
    // Absent from the summaries of older runs: read as 0.
    if (j.contains("phases")) {
      s.exploration_steps = j.at("phases").at("exploration").at("steps").get<long long>();
      s.exploration_seconds = j.at("phases").at("exploration").at("seconds").get<double>();
    }
    s.peak_rss_bytes = j.value("peak_rss_bytes", 0LL);
    if (j.contains("training_policy_velocity") && !j.at("training_policy_velocity").is_null())
      s.training_policy_velocity = j.at("training_policy_velocity").get<double>();
    if (j.contains("collapse_episode") && !j.at("collapse_episode").is_null())
      s.collapse_episode = j.at("collapse_episode").get<int>();
    if (j.contains("q_tables"))
      for (const auto& t : j.at("q_tables")) {
        TableSummary ts;
        for (const auto& f : kTableFields)
          std::visit([&](auto m) { ts.*m = t.at(f.key).get<std::remove_reference_t<decltype(ts.*m)>>(); }, f.member);
        ts.rows_visited = t.at("rows_visited").is_null() ? 0 : t.at("rows_visited").get<std::uint32_t>();
        s.tables.push_back(ts);
      }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": " + e.what());
  }
  return s;
}

}  // namespace crawlerlab
