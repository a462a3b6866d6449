// Shared trainings of `crawlerlab reproduce` (see runs.h).
#include "ui/reproduce/runs.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <cstdio>
#include <optional>

#include "io/errors.h"
#include "learning/parallel.h"
#include "store/config_toml.h"
#include "store/run_folder.h"
#include "store/run_naming.h"
#include "store/sweep.h"
#include "ui/cli.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

TrainedRun result_of(const RunFolder& run, bool reused) {
  const RunSummary sum = run.read_summary();
  TrainedRun r;
  r.params = run.params();
  r.dir = run.dir();
  r.policies = run.read_policies();
  r.best = best_stats(r.policies, r.params.best_count);
  r.converged_episode = sum.converged_episode;
  r.attempts = sum.attempts;
  r.learning_steps = sum.learning_steps;
  r.training_policy_velocity = sum.training_policy_velocity;
  r.collapse_episode = sum.collapse_episode;
  r.learning_seconds = sum.learning_seconds;
  r.eval_seconds = sum.eval_seconds;
  r.reused = reused;
  return r;
}

TrainedRun train_one(const TrainParams& p, const fs::path& dir) {
  // A damaged checkpoint of the same configuration is refused and kept (it may be the only copy
  // of hours of training), never deleted here.
  const HeldRun held = HeldRun::hold(dir, &p, RunUse::carry_on, "reproduce");
  if (held.state() == RunState::complete) return result_of(held.folder(), true);
  std::unique_ptr<Trainer> t;
  try {
    t = held.trainer();
  } catch (const FileError& e) {
    throw FileError(std::string(e.what()) + "; remove " + dir.string() + " to train this run afresh");
  }
  try {
    held.folder().train(*t);
  } catch (const TableMemoryError& e) {
    // Deterministic: the same run would outgrow the limit again, so nothing is kept.
    if (held.state() != RunState::resumable) held.discard();
    TrainedRun skipped;
    skipped.params = p;
    skipped.skipped = e.what();
    return skipped;
  }
  return result_of(held.folder(), false);
}

}  // namespace

double reproduce_memory_gb() {
  const double physical = static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGESIZE));
  return std::min(TrainParams{}.max_table_gb, physical > 0 ? 0.5 * physical / 1e9 : TrainParams{}.max_table_gb);
}

TrainParams reproduce_train_params(const ArchSpec& arch, const ReproduceOptions& o, int wavelength, int seed_index) {
  TrainParams p;
  p.max_table_gb = o.max_table_gb;
  p.arch = arch.kind;
  p.centers = arch.centers;
  p.crawler.suckers = arch.suckers;
  // N = Ns is the default crawler: the same run folder and seed as without a wavelength.
  if (wavelength == arch.suckers) wavelength = 0;
  p.crawler.wavelength = wavelength;
  // The spec alone decides the seed, never which figure asked first; seed index 0 is the seed of
  // a single-seed reproduce, so --seeds S adds runs to it.
  p.seed = run_seed(o.seed, p, {}, seed_index);
  if (o.quick) {
    // A third of the schedule, one attempt and 50 exploration episodes: seconds per run, still
    // long enough for hive to find pi_H and cc K=2 to beat it at Ns = 12.
    p.schedule.episodes = 300;
    p.plateau.start = 300;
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

std::vector<TrainedRun> ensure_runs(const std::vector<ArchSpec>& specs, const ReproduceOptions& o, int wavelength,
                                    int seed_index, bool may_skip) {
  std::vector<TrainedRun> results(specs.size());
  std::vector<TrainParams> params;
  for (const auto& s : specs) {
    params.push_back(reproduce_train_params(s, o, wavelength, seed_index));
    const FieldError err = validate(params.back());
    if (!err.empty() && (err.field != "max_table_gb" || !may_skip))
      throw UsageError("reproduce: " + arch_label(s) + " Ns=" + std::to_string(s.suckers) + ": " + err.message);
    if (!err.empty()) {
      results[params.size() - 1].params = params.back();
      results[params.size() - 1].skipped = err.message;
    }
  }
  const fs::path root = o.out / "runs";
  check_output_dir(root);
  Progress progress;
  std::mutex m;
  int finished = 0;
  parallel_for(static_cast<int>(specs.size()), o.jobs, [&](int i) {
    const TrainParams& p = params[static_cast<size_t>(i)];
    const std::string name = run_name(p, {}, o.quick ? "quick" : "");
    // The training stage (a sweep) records a run that outgrew the memory as failed: not tried again.
    if (may_skip && results[static_cast<size_t>(i)].skipped.empty()) {
      const std::string error = recorded_error(o.out, name);
      if (is_memory_failure(error)) results[static_cast<size_t>(i)].params = p, results[static_cast<size_t>(i)].skipped = error;
    }
    if (results[static_cast<size_t>(i)].skipped.empty()) results[static_cast<size_t>(i)] = train_one(p, root / name);
    std::lock_guard lock(m);
    const auto& r = results[static_cast<size_t>(i)];
    char line[600];
    const std::string n = p.crawler.wavelength != 0 ? " N=" + std::to_string(p.crawler.wavelength) : "";
    if (!r.skipped.empty()) {
      std::snprintf(line, sizeof line, "runs: %d/%zu %s Ns=%d%s skipped: %s", ++finished, specs.size(),
                    arch_label(p.spec()).c_str(), p.crawler.suckers, n.c_str(), r.skipped.c_str());
      progress.done(line);
      return;
    }
    std::snprintf(line, sizeof line, "runs: %d/%zu %s Ns=%d%s %s (best %.4g)", ++finished, specs.size(),
                  arch_label(p.spec()).c_str(), p.crawler.suckers, n.c_str(), r.reused ? "reused" : "trained",
                  r.best_policy().velocity);
    progress.update(line);
  });
  for (const auto& r : results)
    if (!r.skipped.empty() && !may_skip)
      throw std::runtime_error("reproduce: " + arch_label(r.params.spec()) + " Ns=" + std::to_string(r.params.crawler.suckers) +
                               ": " + r.skipped);
  return results;
}

std::vector<std::vector<TrainedRun>> ensure_runs_over_seeds(const std::vector<ArchSpec>& specs, const ReproduceOptions& o,
                                                            bool may_skip) {
  std::vector<std::vector<TrainedRun>> out(specs.size());
  for (int k = 0; k < o.seeds; ++k) {
    std::vector<ArchSpec> these;
    std::vector<size_t> where;
    for (size_t i = 0; i < specs.size(); ++i)
      if (k < fig3_seeds(specs[i], o)) these.push_back(specs[i]), where.push_back(i);
    if (these.empty()) break;
    std::vector<TrainedRun> runs = ensure_runs(these, o, 0, k, may_skip);
    for (size_t j = 0; j < runs.size(); ++j) out[where[j]].push_back(std::move(runs[j]));
  }
  return out;
}

std::vector<CurveRow> read_learning_curve(const fs::path& dir) { return RunFolder::open(dir, "reproduce").read_curve(); }

std::string arch_label(const ArchSpec& a) {
  std::string s(arch_name(a.kind));
  if (takes_centers(a.kind)) s += " K=" + std::to_string(a.centers);
  return s;
}

std::string file_tag(std::string label) {
  for (auto& c : label)
    if (c == ' ' || c == '=') c = '_';
  return label;
}

}  // namespace crawlerlab::cli
