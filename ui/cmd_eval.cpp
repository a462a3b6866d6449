// `crawlerlab eval`: re-evaluate the policies of a run folder, or one policy file (MODEL.md
// section 6: fresh crawler, equilibration, 20000 greedy steps).
#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "io/npy.h"
#include "learning/policy_set.h"
#include "ui/cli.h"
#include "ui/config.h"
#include "ui/policy_file.h"
#include "ui/train_config.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

struct EvalCmdOptions {
  std::string target;
  bool json = false;
};

// Reads policies.csv: id, multiplicity, velocity, first_episode.
std::vector<StoredPolicy> read_policy_rows(const fs::path& path) {
  std::string text;
  try {
    text = read_file(path);
  } catch (const FileError& e) {
    throw UsageError(std::string("RUN_DIR: ") + e.what());
  }
  std::istringstream in(text);
  std::string line;
  std::getline(in, line);
  if (line != "id,multiplicity,velocity,first_episode") throw UsageError("RUN_DIR: " + path.string() + ": unexpected header");
  std::vector<StoredPolicy> rows;
  int n = 1;
  while (std::getline(in, line)) {
    ++n;
    StoredPolicy s;
    int id = -1;
    if (std::sscanf(line.c_str(), "%d,%d,%lf,%d", &id, &s.multiplicity, &s.velocity, &s.first_episode) != 4 ||
        id != static_cast<int>(rows.size()))
      throw UsageError("RUN_DIR: " + path.string() + ":" + std::to_string(n) + ": malformed row");
    rows.push_back(s);
  }
  return rows;
}

int eval_run(const fs::path& dir, bool json) {
  TrainParams p;
  apply_train_document(parse_toml_file(dir / "config.toml", "RUN_DIR"), p, "RUN_DIR " + (dir / "config.toml").string());
  p = resolve(p);
  if (auto err = validate(p); !err.empty()) throw UsageError("RUN_DIR: " + (dir / "config.toml").string() + ": " + err);
  auto rows = read_policy_rows(dir / "policies.csv");
  NpyArray flat;
  try {
    flat = read_npy(dir / "policies.npy");
  } catch (const FileError& e) {
    throw UsageError(std::string("RUN_DIR: ") + e.what());
  }
  if (flat.shape.size() != 2 || flat.shape[0] != rows.size())
    throw UsageError("RUN_DIR: policies.npy does not match policies.csv");
  PolicySet set;
  std::vector<double> stored;
  for (size_t i = 0; i < rows.size(); ++i) {
    std::vector<std::int32_t> row(flat.shape[1]);
    for (size_t c = 0; c < row.size(); ++c) row[c] = static_cast<std::int32_t>(flat.data[i * flat.shape[1] + c]);
    try {
      rows[i].policy = unflatten(p.arch, row);
    } catch (const std::invalid_argument& e) {
      throw UsageError("RUN_DIR: policies.npy row " + std::to_string(i) + ": " + e.what());
    }
    stored.push_back(rows[i].velocity);
    set.add_stored(rows[i]);
  }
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
                      {"arch", std::string(arch_name(p.arch.kind))},
                      {"suckers", p.crawler.suckers},
                      {"centers", p.arch.centers},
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
