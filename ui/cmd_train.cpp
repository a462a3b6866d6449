// `crawlerlab train`: learn a policy with one architecture and the protocol of docs/model.md
// ("Training protocol"), writing a resumable run folder. Parsing and composition only; the protocol is
// learning/trainer.h.
#include <algorithm>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <unistd.h>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
#include "io/atomic_file.h"
#include "learning/trainer.h"
#include "store/config_toml.h"
#include "store/run_folder.h"
#include "store/run_naming.h"
#include "ui/cli.h"
#include "ui/field_options.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

struct TrainOptions {
  std::string out, config, resume;
  bool json = false, out_given = false, lanes_given = false;
  int seeds = 1, lanes = CrawlerLanes::kLanes;
  GivenFields crawler, training;  // field -> command-line text, from the field tables
};

// Set by SIGINT, read by the trainer every few milliseconds. A signal handler can only reach a
// variable of static storage, hence this one file-local flag.
// SIGTERM too: it is what a batch scheduler sends at a job's time limit.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_sigint(int sig) { g_interrupted = sig; }

TrainParams params_from_options(const TrainOptions& o) {
  TrainParams p;
  bool arch_given = o.training.count("arch") > 0, centers_given = o.training.count("centers") > 0;
  bool config_centers = false, config_best_count = false;
  if (!o.config.empty()) {
    const toml::table doc = parse_toml_file(o.config, "--config");
    apply_train_document(doc, p, "--config " + o.config);
    if (const toml::table* t = doc["training"].as_table()) {
      arch_given = arch_given || t->contains("arch");
      config_centers = t->contains("centers");
      centers_given = centers_given || config_centers;
      config_best_count = t->contains("best_count");
    }
  }
  if (!arch_given)
    throw UsageError("--arch: required, here or as training.arch in --config (" + joined_arch_names(", ", " or ") + ")");
  apply_given(o.crawler, crawler_fields(), p.crawler);
  apply_given(o.training, train_fields(), p);
  if (o.training.count("centers") && !has_centers(p.arch)) throw UsageError("--centers: only for cc, cc-hive and central");
  if (takes_centers(p.arch) && !centers_given)
    throw UsageError("--centers: required for " + std::string(arch_name(p.arch)));
  if (p.arch == ArchKind::central && p.centers != 1 && o.training.count("centers"))
    throw UsageError("--centers: central has one centre (use cc --centers K)");
  // A run's own config.toml holds centers = 0 (sucker agents) or 1 (central): those mean what
  // the architecture implies; any other value would be dropped, so it is refused.
  if (config_centers && !o.training.count("centers") && p.centers != (p.arch == ArchKind::central ? 1 : 0) &&
      !takes_centers(p.arch))
    throw UsageError("--config " + o.config + ": training.centers: " + std::to_string(p.centers) + " is not for " +
                     std::string(arch_name(p.arch)) + (p.arch == ArchKind::central ? " (one centre)" : " (no control centres)") +
                     (o.training.count("arch") ? ", the architecture --arch gives" : ""));
  require_valid(validate(p.crawler));
  p = resolve(p);
  require_valid(validate(p));
  // The statistics take the best of exploration_episodes + 1 policies: a larger count given on
  // purpose would silently shrink to that.
  if ((o.training.count("best_count") || config_best_count) && p.best_count > p.exploration_episodes + 1)
    throw UsageError((o.training.count("best_count") ? "--best-count" : "--config " + o.config + ": training.best_count") +
                     ": " + std::to_string(p.best_count) + " is more than the " + std::to_string(p.exploration_episodes + 1) +
                     " policies training stores (exploration_episodes + 1)");
  return p;
}

std::string format_duration(double s) {
  char buf[64];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

// The progress line after an episode of a run of `p`.
std::string episode_line(const TrainParams& p, const EpisodeInfo& info) {
  const CurveRow& r = *info.report->row;
  double g = 0;
  for (double v : r.g) g += v;
  g /= static_cast<double>(r.g.size());
  const int frozen = info.report->frozen_tables;
  char line[256];
  std::snprintf(line, sizeof line, "%s %s ep %d (attempt %d) eps %.4f alpha %.4f G %.6g%s | %.3g steps/s, ETA %s",
                std::string(arch_name(p.arch)).c_str(), r.phase == TrainPhase::training ? "train" : "explore", r.episode,
                r.attempt, r.epsilon, r.alpha, g,
                frozen ? (" frozen " + std::to_string(frozen) + "/" + std::to_string(info.report->tables)).c_str() : "",
                info.steps_per_second, format_duration(info.eta_seconds).c_str());
  return line;
}

// While alive, SIGINT and SIGTERM ask for a checkpoint and a clean stop; the handlers before
// (io/atomic_file's clean-up) come back however training ends.
struct SignalScope {
  void (*previous_int)(int) = std::signal(SIGINT, on_sigint);
  void (*previous_term)(int) = std::signal(SIGTERM, on_sigint);
  ~SignalScope() {
    std::signal(SIGINT, previous_int);
    std::signal(SIGTERM, previous_term);
  }
};

// The line `train` prints for a completed run.
void print_run_line(const RunFolder& folder, const RunSummary& s) {
  std::printf("%s on %d suckers: converged at episode %s after %d attempt(s); best velocity %.10g, best-%d mean %.6g +- %.3g; "
              "%d unique policies; %.3g steps/s; %s\n",
              s.arch.c_str(), s.suckers, s.converged_episode > 0 ? std::to_string(s.converged_episode).c_str() : "(none)",
              s.attempts, s.best_velocity, folder.params().best_count, s.best_half_mean, s.best_half_std, s.unique_policies,
              s.steps_per_second, folder.dir().c_str());
}

// `train --seeds S`: S runs of seeds SEED .. SEED + S - 1, each its own folder under --out
// (default runs/), trained together in lanes where they are enough to gain
// (TrainerLanes::members_worth_lanes); the same command again continues an interrupted one.
int run_train_seeds(const TrainOptions& o) {
  if (!o.resume.empty()) throw UsageError("--seeds: not with --resume (run the same command again to continue its runs)");
  if (o.out_given && o.out.empty()) throw UsageError("--out: must not be empty");
  const TrainParams base = params_from_options(o);
  if (base.seed > std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(o.seeds - 1))
    throw UsageError("--seeds: seeds " + std::to_string(base.seed) + " and on would pass 2^64 - 1");
  const fs::path parent = o.out.empty() ? fs::path("runs") : fs::path(o.out);
  // Every folder is taken before any trains: a busy or foreign one refuses the command whole.
  std::vector<HeldRun> held;
  std::vector<TrainParams> params;
  for (int i = 0; i < o.seeds; ++i) {
    TrainParams p = base;
    p.seed = base.seed + static_cast<std::uint64_t>(i);
    params.push_back(p);
  }
  try {
    for (const auto& p : params) held.push_back(HeldRun::hold(parent / run_name(p), &p, RunUse::carry_on, "--out"));
  } catch (...) {
    for (const auto& h : held)
      if (h.state() == RunState::fresh) h.discard();  // what this command made, before the refusal
    throw;
  }
  std::vector<std::unique_ptr<Trainer>> trainers;
  std::vector<RunJob> jobs;
  std::vector<size_t> job_run;
  for (size_t i = 0; i < held.size(); ++i) {
    if (held[i].state() == RunState::complete) continue;
    try {
      trainers.push_back(held[i].trainer());
    } catch (const FileError& e) {
      throw UsageError(std::string("--out: ") + e.what());
    }
    RunJob job;
    job.folder = &held[i].folder();
    job.trainer = trainers.back().get();
    jobs.push_back(std::move(job));
    job_run.push_back(i);
  }
  Progress progress(false, o.json);
  int finished = static_cast<int>(held.size() - jobs.size());
  RunsHooks hooks;
  hooks.should_stop = [] { return g_interrupted != 0; };
  hooks.on_episode = [&](int j, const EpisodeInfo& info) {
    if (info.report->finished) ++finished;
    progress.update("seeds: " + std::to_string(finished) + "/" + std::to_string(o.seeds) + " done | seed " +
                    std::to_string(params[job_run[static_cast<size_t>(j)]].seed) + " " + episode_line(base, info));
  };
  g_interrupted = 0;
  bool completed = true;
  {
    SignalScope scope;
    completed = train_runs(jobs, o.lanes, hooks);
  }
  int failed = 0;
  for (size_t k = 0; k < jobs.size(); ++k) {
    if (!jobs[k].error) continue;
    ++failed;
    const HeldRun& h = held[job_run[k]];
    std::string what;
    try {
      std::rethrow_exception(jobs[k].error);
    } catch (const std::exception& e) {
      what = e.what();
    }
    // As a single run: nothing worth keeping of a deterministic failure, or of a run that saved nothing.
    if (h.state() != RunState::resumable && !h.folder().has_checkpoint()) h.discard();
    std::fprintf(stderr, "crawlerlab: train: %s failed: %s\n", h.folder().dir().c_str(), what.c_str());
  }
  if (!completed) {
    progress.done("interrupted: checkpoints written; the same command continues");
    return 128 + static_cast<int>(g_interrupted);
  }
  progress.done("done: " + std::to_string(o.seeds - failed) + " of " + std::to_string(o.seeds) + " seeds");
  nlohmann::json all = nlohmann::json::array();
  for (const auto& h : held) {
    if (!h.folder().complete()) continue;
    if (o.json) all.push_back(nlohmann::json::parse(read_file(h.folder().summary_path())));
    else print_run_line(h.folder(), h.folder().read_summary());
  }
  if (o.json) print_json(all);
  return failed > 0 ? kExitFailure : kExitOk;
}

int run_train(const TrainOptions& o) {
  if (o.seeds < 1 || o.seeds > 1024) throw UsageError("--seeds: must be in 1..1024 (got " + std::to_string(o.seeds) + ")");
  check_lanes_option(o.lanes);
  if (o.seeds > 1) return run_train_seeds(o);
  if (o.lanes_given) throw UsageError("--lanes: only with --seeds (one run has no lanes to share)");
  std::optional<HeldRun> held;
  if (!o.resume.empty()) {
    // Everything comes from the run folder; only --json may accompany --resume.
    if (!o.out.empty() || !o.config.empty() || !o.crawler.empty() || !o.training.empty())
      throw UsageError("--resume: takes the run's parameters from its config.toml; give no other option but --json");
    held = HeldRun::hold(o.resume, nullptr, RunUse::resume, "--resume");
  } else {
    const TrainParams p = params_from_options(o);
    // Everything is validated before the folder is taken: bad input leaves nothing behind.
    if (o.out_given && o.out.empty()) throw UsageError("--out: must not be empty");
    const fs::path dir = o.out.empty() ? fs::path("runs") / run_name(p) : fs::path(o.out);
    held = HeldRun::hold(dir, &p, RunUse::start, "--out");
  }
  const bool fresh = held->state() != RunState::resumable;
  const RunFolder* folder = &held->folder();
  std::unique_ptr<Trainer> trainer;
  try {
    trainer = held->trainer();
  } catch (const FileError& e) {
    throw UsageError(std::string("--resume: ") + e.what());
  }
  const TrainParams& p = folder->params();

  // A terminal gets a live line; logs, pipes and --json runs one line every few seconds.
  Progress progress(false, o.json);
  TrainHooks hooks;
  hooks.should_stop = [] { return g_interrupted != 0; };
  hooks.on_episode = [&](const EpisodeInfo& info) { progress.update(episode_line(p, info)); };
  g_interrupted = 0;
  TrainStatus status;
  {
    SignalScope scope;
    try {
      status = folder->train(*trainer, hooks);
    } catch (const NumericalInstability&) {
      // The same configuration fails the same way on every resume: nothing worth keeping.
      if (fresh) held->discard();
      throw;
    } catch (const TableMemoryError&) {
      if (fresh) held->discard();  // likewise: the limit is part of the configuration
      throw;
    } catch (...) {
      if (fresh && !folder->has_checkpoint()) held->discard();  // nothing to resume
      throw;
    }
  }
  if (status == TrainStatus::interrupted) {
    progress.done("interrupted: checkpoint written; continue with: crawlerlab train --resume " + folder->dir().string());
    return 128 + static_cast<int>(g_interrupted);  // the shell's code for a run stopped by that signal
  }
  const RunSummary s = folder->read_summary();
  progress.done("done: " + std::to_string(s.unique_policies) + " unique policies, best velocity " + std::to_string(s.best_velocity));
  if (o.json) {
    print_json(nlohmann::json::parse(read_file(folder->summary_path())));  // what the folder says, exactly
  } else {
    print_run_line(*folder, s);
  }
  return kExitOk;
}

}  // namespace

void add_train_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<TrainOptions>();
  auto* sub = app.add_subcommand("train", "Learn a crawling policy (docs/model.md) and store the run in a folder");
  add_field_option(sub, *find_field(train_fields(), "arch"), o->training, "-a");
  sub->add_option_function<std::string>("--out,-o", [o](const std::string& v) { o->out = v; o->out_given = true; },
                                        "Run folder (default runs/ARCH-nsN[-kK]-seedS); refused when it holds anything "
                                        "but a run stopped before its first checkpoint, or another process writes it");
  sub->add_option("--config", o->config, "TOML file with [crawler] and [training] tables (options override it)");
  sub->add_option("--resume", o->resume, "Continue the interrupted run in this folder (refused while another process writes it)");
  sub->add_option("--seeds", o->seeds,
                  "Train this many runs, of seeds --seed .. --seed + S - 1, each its own folder under --out (default "
                  "runs/); the same command again continues them [1..1024]")
      ->capture_default_str();
  add_lanes_option(sub, o->lanes, o->lanes_given);
  sub->add_flag("--json", o->json, "Print one JSON summary on stdout (with --seeds, an array of them)");
  // Every [crawler] and [training] field is an option too (_ as -), from the field tables.
  add_field_options(sub, crawler_fields(), o->crawler);
  add_field_options(sub, train_fields(), o->training, {"arch"});
  sub->callback([o, &action] { action = [o] { return run_train(*o); }; });
}

}  // namespace crawlerlab::cli
