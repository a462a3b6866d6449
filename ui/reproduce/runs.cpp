// Shared trainings of `crawlerlab reproduce` (see runs.h).
#include "ui/reproduce/runs.h"

#include <chrono>
#include <mutex>
#include <cstdio>
#include <sstream>

#include "io/npy.h"
#include "engine/random.h"
#include "learning/parallel.h"
#include "ui/cli.h"
#include "ui/config.h"
#include "ui/policy_file.h"
#include "ui/train_config.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

std::vector<std::string> split(const std::string& line, char sep = ',') {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  return out;
}

// The run's seed depends on the spec only, never on which figure asked first.
std::uint64_t run_seed(const ArchSpec& a, int wavelength, std::uint64_t base) {
  const auto key = static_cast<std::uint64_t>(wavelength) * 1000000000u +
                   static_cast<std::uint64_t>(static_cast<int>(a.kind)) * 1000000u +
                   static_cast<std::uint64_t>(a.suckers) * 1000u + static_cast<std::uint64_t>(a.centers);
  return derive_seed(base, key);
}

// Reads policies.csv and policies.npy back into a PolicySet.
PolicySet read_policies(const fs::path& dir, const ArchSpec& spec) {
  std::istringstream csv(read_file(dir / "policies.csv"));
  const NpyArray npy = read_npy(dir / "policies.npy");
  std::string line;
  std::getline(csv, line);  // header
  PolicySet set;
  const size_t cols = npy.shape.size() == 2 ? npy.shape[1] : 0;
  for (size_t row = 0; std::getline(csv, line); ++row) {
    const auto f = split(line);
    if (f.size() < 4 || row >= npy.shape[0]) throw FileError((dir / "policies.csv").string() + ": malformed");
    std::vector<std::int32_t> flat(cols);
    for (size_t c = 0; c < cols; ++c) flat[c] = static_cast<std::int32_t>(npy.data[row * cols + c]);
    StoredPolicy s;
    s.policy = unflatten(spec, flat);
    s.multiplicity = std::stoi(f[1]);
    s.velocity = std::stod(f[2]);
    s.first_episode = std::stoi(f[3]);
    set.add_stored(s);
  }
  return set;
}

// What cmd_train's summary holds, enough to read a run back without its Trainer.
nlohmann::json run_summary(const RunResult& r) {
  nlohmann::json j;
  j["arch"] = std::string(arch_name(r.params.arch.kind));
  j["suckers"] = r.params.crawler.suckers;
  j["centers"] = r.params.arch.centers;
  j["seed"] = r.params.seed;
  j["converged_episode"] = r.converged_episode;
  j["attempts"] = r.attempts;
  j["unique_policies"] = r.policies.policies().size();
  j["best_velocity"] = r.best_policy().velocity;
  j["best_half_mean"] = r.best.mean;
  j["best_half_std"] = r.best.std;
  j["best_half_count"] = r.best.count;
  j["learning_steps"] = r.learning_steps;
  j["learning_seconds"] = r.learning_seconds;
  j["eval_seconds"] = r.eval_seconds;
  return j;
}

RunResult read_back(const TrainParams& p, const fs::path& dir) {
  const auto j = nlohmann::json::parse(read_file(dir / "summary.json"));
  RunResult r;
  r.params = p;
  r.dir = dir;
  r.policies = read_policies(dir, p.arch);
  r.best = best_stats(r.policies, p.best_count);
  r.converged_episode = j.at("converged_episode").get<int>();
  r.attempts = j.at("attempts").get<int>();
  r.learning_steps = j.at("learning_steps").get<long long>();
  r.learning_seconds = j.at("learning_seconds").get<double>();
  r.eval_seconds = j.at("eval_seconds").get<double>();
  r.reused = true;
  return r;
}

RunResult train_one(const TrainParams& p, const fs::path& dir) {
  const std::string config = toml_text(train_config_document(p));
  std::error_code ec;
  const bool same = fs::is_regular_file(dir / "config.toml", ec) && read_file(dir / "config.toml") == config;
  if (same && fs::is_regular_file(dir / "summary.json", ec)) return read_back(p, dir);
  std::unique_ptr<Trainer> t;
  if (same && fs::is_regular_file(dir / "checkpoint.bin", ec)) {
    try {
      t = Trainer::resume(p, dir);
    } catch (const FileError&) {
      t.reset();  // a checkpoint of other parameters: train afresh below
    }
  }
  if (!t) {
    fs::remove_all(dir, ec);
    make_output_dir(dir);
    write_file_atomic(dir / "config.toml", config);
    t = std::make_unique<Trainer>(p, dir);
  }
  const auto t0 = std::chrono::steady_clock::now();
  t->run();
  RunResult r;
  r.params = p;
  r.dir = dir;
  r.policies = t->policies();
  r.best = best_stats(r.policies, p.best_count);
  r.converged_episode = t->converged_episode();
  r.attempts = t->attempts();
  r.learning_steps = t->learning_steps();
  r.learning_seconds = t->learning_seconds();
  // The trainer times its learning steps; the rest of this session's wall time is evaluation.
  r.eval_seconds = std::max(0.0, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() -
                                     t->learning_seconds());
  const StoredPolicy& best = r.best_policy();
  write_json(dir / "best_policy.json", policy_json(best.policy, best.velocity, &p.crawler));
  write_json(dir / "summary.json", run_summary(r));  // last: its presence marks a complete run
  return r;
}

}  // namespace

TrainParams reproduce_train_params(const ArchSpec& arch, const ReproduceOptions& o, int wavelength) {
  TrainParams p;
  p.arch = arch;
  p.crawler.suckers = arch.suckers;
  // N = Ns is the default crawler: the same run folder and seed as without a wavelength.
  if (wavelength == arch.suckers) wavelength = 0;
  p.crawler.wavelength = wavelength;
  p.seed = run_seed(arch, wavelength, o.seed);
  if (o.quick) {
    // A third of the schedule, one attempt and 50 exploration episodes: seconds per run, still
    // long enough for hive to find pi_H and cc K=2 to beat it at Ns = 12.
    p.schedule_episodes = 300;
    p.plateau_start = 300;
    p.max_episodes = 400;
    p.max_attempts = 1;
    p.exploration_episodes = 50;
    p.best_count = 25;
    switch (arch.kind) {
      case ArchKind::hive: p.steps_per_episode = 3000; break;
      case ArchKind::distributed: p.steps_per_episode = 10000; break;
      case ArchKind::central: p.steps_per_episode = 20000; break;
      default: p.steps_per_episode = 30000; break;
    }
  }
  return resolve(p);
}

std::string run_name(const TrainParams& p, bool quick) {
  std::string name = std::string(arch_name(p.arch.kind)) + "-ns" + std::to_string(p.crawler.suckers);
  if (p.arch.kind == ArchKind::cc || p.arch.kind == ArchKind::cc_hive) name += "-k" + std::to_string(p.arch.centers);
  if (p.crawler.wavelength != 0) name += "-wavelength" + std::to_string(p.crawler.wavelength);
  name += "-seed" + std::to_string(p.seed);
  return quick ? name + "-quick" : name;
}

std::vector<RunResult> ensure_runs(const std::vector<ArchSpec>& specs, const ReproduceOptions& o, int wavelength) {
  std::vector<RunResult> results(specs.size());
  std::vector<TrainParams> params;
  for (const auto& s : specs) {
    params.push_back(reproduce_train_params(s, o, wavelength));
    const std::string err = validate(params.back());
    if (!err.empty()) throw UsageError("reproduce: " + arch_label(s) + " Ns=" + std::to_string(s.suckers) + ": " + err);
  }
  const fs::path root = o.out / "runs";
  make_output_dir(root);
  Progress progress;
  std::mutex m;
  int finished = 0;
  parallel_for(static_cast<int>(specs.size()), o.jobs, [&](int i) {
    const TrainParams& p = params[static_cast<size_t>(i)];
    results[static_cast<size_t>(i)] = train_one(p, root / run_name(p, o.quick));
    std::lock_guard lock(m);
    const auto& r = results[static_cast<size_t>(i)];
    char line[200];
    const std::string n = p.crawler.wavelength != 0 ? " N=" + std::to_string(p.crawler.wavelength) : "";
    std::snprintf(line, sizeof line, "runs: %d/%zu %s Ns=%d%s %s (best %.4g)", ++finished, specs.size(),
                  arch_label(p.arch).c_str(), p.crawler.suckers, n.c_str(), r.reused ? "reused" : "trained",
                  r.best_policy().velocity);
    progress.update(line);
  });
  return results;
}

std::vector<CurveRow> read_learning_curve(const fs::path& dir) {
  std::istringstream csv(read_file(dir / "learning_curve.csv"));
  std::string line;
  std::getline(csv, line);
  std::vector<CurveRow> rows;
  while (std::getline(csv, line)) {
    const auto f = split(line);
    if (f.size() < 7) throw FileError((dir / "learning_curve.csv").string() + ": malformed");
    CurveRow r;
    r.phase = f[0] == "training" ? TrainPhase::training : TrainPhase::exploration;
    r.attempt = std::stoi(f[1]);
    r.episode = std::stoi(f[2]);
    r.steps = std::stoll(f[3]);
    r.epsilon = std::stod(f[4]);
    r.alpha = std::stod(f[5]);
    for (size_t k = 6; k < f.size(); ++k) r.g.push_back(std::stod(f[k]));
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string arch_label(const ArchSpec& a) {
  std::string s(arch_name(a.kind));
  if (a.kind == ArchKind::cc || a.kind == ArchKind::cc_hive) s += " K=" + std::to_string(a.centers);
  return s;
}

std::string file_tag(std::string label) {
  for (auto& c : label)
    if (c == ' ' || c == '=') c = '_';
  return label;
}

}  // namespace crawlerlab::cli
