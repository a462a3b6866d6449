// `crawlerlab eval`: re-evaluate the policies of a run folder, or one policy file
// (docs/model.md, "Evaluation": fresh crawler, equilibration, 20000 greedy steps).
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include <CLI/CLI.hpp>

#include "learning/evaluation.h"
#include "learning/policy_set.h"
#include "store/policy_file.h"
#include "store/run_folder.h"
#include "ui/cli.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

struct EvalCmdOptions {
  std::string target;
  bool json = false;
};

int eval_run(const fs::path& dir, bool json) {
  const RunFolder run = RunFolder::open(dir, "RUN_DIR");
  const TrainParams& p = run.params();
  if (!run.complete()) throw UsageError("RUN_DIR: " + dir.string() + " " + run.incomplete_message());
  PolicySet set;
  try {
    set = run.read_policies();
  } catch (const FileError& e) {
    throw UsageError(std::string("RUN_DIR: ") + e.what());
  }
  std::vector<double> stored;
  for (const auto& s : set.policies()) stored.push_back(s.velocity);
  EvalOptions eo;
  eo.steps = p.eval_steps;
  set.evaluate_all(p.crawler, eo);
  const BestStats stats = best_stats(set, p.best_count);
  bool same = true;
  nlohmann::json list = nlohmann::json::array();
  for (size_t i = 0; i < set.policies().size(); ++i) {
    const auto& s = set.policies()[i];
    same = same && s.velocity == stored[i];
    list.push_back({{"id", i}, {"multiplicity", s.multiplicity}, {"velocity", s.velocity}, {"stored_velocity", stored[i]}});
  }
  const auto& best = set.policies()[static_cast<size_t>(set.best())];
  nlohmann::json j = {{"run", dir.string()},
                      {"arch", std::string(arch_name(p.arch))},
                      {"suckers", p.crawler.suckers},
                      {"centers", p.centers},
                      {"unique_policies", set.policies().size()},
                      {"best_policy_id", set.best()},
                      {"best_velocity", best.velocity},
                      {"best_half_mean", stats.mean},
                      {"best_half_std", stats.std},
                      {"matches_stored", same},
                      {"policies", list}};
  if (json) {
    print_json(j);
  } else {
    std::printf("%s: %zu unique policies, best velocity %.10g, best-%d mean %.6g +- %.3g; %s the stored velocities\n",
                dir.c_str(), set.policies().size(), best.velocity, p.best_count, stats.mean, stats.std,
                same ? "equal to" : "DIFFERENT from");
  }
  return same ? kExitOk : kExitFailure;
}

int eval_file(const fs::path& path, bool json) {
  PolicyFile f = load_policy_file(path, "POLICY_FILE");
  CrawlerParams crawler;
  crawler.suckers = f.policy.spec.suckers;
  if (f.crawler) crawler = *f.crawler;
  GreedyController controller(f.policy, path.string());
  const EvalResult r = evaluate(crawler, controller);
  nlohmann::json j = {{"policy", path.string()},
                      {"arch", std::string(arch_name(f.policy.spec.kind))},
                      {"suckers", crawler.suckers},
                      {"velocity", r.velocity},
                      {"steps", r.steps}};
  if (f.velocity) j["stored_velocity"] = *f.velocity;
  if (json) print_json(j);
  else std::printf("%s (%s, %d suckers): velocity %.10g\n", path.c_str(), j["arch"].get<std::string>().c_str(),
                   crawler.suckers, r.velocity);
  return kExitOk;
}

int run_eval(const EvalCmdOptions& o) {
  std::error_code ec;
  if (fs::is_directory(o.target, ec)) return eval_run(o.target, o.json);
  if (fs::is_regular_file(o.target, ec)) return eval_file(o.target, o.json);
  throw UsageError("RUN_DIR|POLICY_FILE: " + o.target + " is neither a run folder nor a policy file");
}

}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<EvalCmdOptions>();
  auto* sub = app.add_subcommand("eval", "Re-evaluate the policies of a run folder, or one policy file");
  sub->add_option("target", o->target, "RUN_DIR or POLICY_FILE")->required();
  sub->add_flag("--json", o->json, "Print one JSON object on stdout");
  sub->callback([o, &action] { action = [o] { return run_eval(*o); }; });
}

}  // namespace crawlerlab::cli
