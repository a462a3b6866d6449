// `crawlerlab train`: learn a policy with one architecture and the protocol of MODEL.md
// section 6, writing a resumable run folder. Parsing and composition only; the protocol is
// learning/trainer.h.
#include <algorithm>
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <unistd.h>
#include <vector>

#include "engine/crawler.h"
#include "io/atomic_file.h"
#include "learning/trainer.h"
#include "store/config_toml.h"
#include "store/run_folder.h"
#include "ui/cli.h"
#include "ui/field_options.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

struct TrainOptions {
  std::string arch;
  std::string out, config, resume;
  bool json = false;
  GivenFields crawler, training;  // field -> command-line text, from the field tables
};

// Set by SIGINT, read by the trainer every few milliseconds. A signal handler can only reach a
// variable of static storage, hence this one file-local flag.
// SIGTERM too: it is what a batch scheduler sends at a job's time limit.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_sigint(int sig) { g_interrupted = sig; }

TrainParams params_from_options(const TrainOptions& o) {
  TrainParams p;
  bool arch_given = false, centers_given = o.training.count("centers") > 0;
  if (!o.config.empty()) {
    const toml::table doc = parse_toml_file(o.config, "--config");
    apply_train_document(doc, p, "--config " + o.config);
    if (const toml::table* t = doc["training"].as_table()) {
      arch_given = t->contains("arch");
      centers_given = centers_given || t->contains("centers");
    }
  }
  if (!o.arch.empty()) {
    const auto kind = arch_from_name(o.arch);
    if (!kind) throw UsageError("--arch: unknown architecture '" + o.arch + "' (expected distributed, hive, cc, cc-hive or central)");
    p.arch = *kind;
    arch_given = true;
  }
  if (!arch_given) throw UsageError("--arch: required, here or as training.arch in --config (distributed, hive, cc, cc-hive or central)");
  apply_given(o.crawler, crawler_fields(), p.crawler);
  apply_given(o.training, train_fields(), p);
  if (o.training.count("centers") && !has_centers(p.arch)) throw UsageError("--centers: only for cc, cc-hive and central");
  if ((p.arch == ArchKind::cc || p.arch == ArchKind::cc_hive) && !centers_given)
    throw UsageError("--centers: required for " + std::string(arch_name(p.arch)));
  if (p.arch == ArchKind::central && p.centers != 1 && o.training.count("centers"))
    throw UsageError("--centers: central has one centre (use cc --centers K)");
  require_valid(validate(p.crawler));
  p = resolve(p);
  require_valid(validate(p));
  return p;
}

std::string format_duration(double s) {
  char buf[64];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

// What a new run adds to its folder, so that a run that fails (a numerical instability, a
// full disk before the first checkpoint) can take it away again: a folder this command made
// goes entirely, an existing one keeps the entries it had.
class FreshRunFiles {
 public:
  explicit FreshRunFiles(const fs::path& dir) : dir_(dir) {
    std::error_code ec;
    top_ = dir;
    while (!top_.empty() && !fs::exists(top_, ec)) top_ = top_.parent_path();
    if (top_ != dir) return;  // made by this run
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) before_.push_back(it->path().filename());
  }
  // Removes what this run wrote; the folders it made too.
  void discard() const {
    std::error_code ec;
    if (top_ != dir_) {
      fs::remove_all(dir_, ec);
      for (fs::path p = dir_.parent_path(); !p.empty() && p != top_; p = p.parent_path()) fs::remove(p, ec);
      return;
    }
    std::vector<fs::path> added;
    for (fs::directory_iterator it(dir_, ec), end; !ec && it != end; it.increment(ec))
      if (std::find(before_.begin(), before_.end(), it->path().filename()) == before_.end()) added.push_back(it->path());
    for (const auto& p : added) fs::remove_all(p, ec);
  }

 private:
  fs::path dir_, top_;
  std::vector<fs::path> before_;
};

int run_train(const TrainOptions& o) {
  std::optional<RunFolder> folder;
  std::optional<FreshRunFiles> fresh;  // a new run, not a resumed one
  std::unique_ptr<Trainer> trainer;
  if (!o.resume.empty()) {
    // Everything comes from the run folder; only --json may accompany --resume.
    if (!o.arch.empty() || !o.out.empty() || !o.config.empty() || !o.crawler.empty() || !o.training.empty())
      throw UsageError("--resume: takes the run's parameters from its config.toml; give no other option but --json");
    folder = RunFolder::open(o.resume, "--resume");
    if (!folder->has_checkpoint()) {
      if (folder->complete()) throw UsageError("--resume: " + o.resume + " holds a completed run");
      throw UsageError("--resume: " + o.resume + " " + folder->incomplete_message());
    }
    try {
      trainer = folder->resume();
    } catch (const FileError& e) {
      throw UsageError(std::string("--resume: ") + e.what());
    }
  } else {
    const TrainParams p = params_from_options(o);
    // Everything is validated before the folder is made: bad input leaves nothing behind.
    const fs::path dir = o.out.empty() ? fs::path("runs") / run_name(p) : fs::path(o.out);
    fresh.emplace(dir);
    try {
      folder = RunFolder::create(dir, p);
    } catch (...) {
      fresh->discard();  // a folder made but config.toml not written (a full disk)
      throw;
    }
    trainer = std::make_unique<Trainer>(p);
  }
  const TrainParams& p = folder->params();

  // A terminal gets a live line; logs, pipes and --json runs one line every few seconds.
  Progress progress(false, o.json);
  TrainHooks hooks;
  hooks.should_stop = [] { return g_interrupted != 0; };
  hooks.on_episode = [&](const EpisodeInfo& info) {
    const CurveRow& r = *info.report->row;
    double g = 0;
    for (double v : r.g) g += v;
    g /= static_cast<double>(r.g.size());
    const int frozen = info.report->frozen_tables;
    char line[256];
    std::snprintf(line, sizeof line, "%s %s ep %d (attempt %d) eps %.4f alpha %.4f G %.6g%s | %.3g steps/s, ETA %s",
                  std::string(arch_name(p.arch)).c_str(), r.phase == TrainPhase::training ? "train" : "explore",
                  r.episode, r.attempt, r.epsilon, r.alpha, g,
                  frozen ? (" frozen " + std::to_string(frozen) + "/" + std::to_string(info.report->tables)).c_str() : "",
                  info.steps_per_second, format_duration(info.eta_seconds).c_str());
    progress.update(line);
  };
  g_interrupted = 0;
  // While training, SIGINT and SIGTERM ask for a checkpoint and a clean stop; the handlers
  // before (io/atomic_file's clean-up) come back however train() ends.
  struct SignalScope {
    void (*previous_int)(int) = std::signal(SIGINT, on_sigint);
    void (*previous_term)(int) = std::signal(SIGTERM, on_sigint);
    ~SignalScope() {
      std::signal(SIGINT, previous_int);
      std::signal(SIGTERM, previous_term);
    }
  };
  TrainStatus status;
  {
    SignalScope scope;
    try {
      status = folder->train(*trainer, hooks);
    } catch (const NumericalInstability&) {
      // The same configuration fails the same way on every resume: nothing worth keeping.
      if (fresh) fresh->discard();
      throw;
    } catch (const TableMemoryError&) {
      if (fresh) fresh->discard();  // likewise: the limit is part of the configuration
      throw;
    } catch (...) {
      if (fresh && !folder->has_checkpoint()) fresh->discard();  // nothing to resume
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
    print_json(nlohmann::json::parse(read_file(folder->dir() / "summary.json")));  // what the folder says, exactly
  } else {
    std::printf("%s on %d suckers: converged at episode %s after %d attempt(s); best velocity %.10g, best-%d mean %.6g +- %.3g; "
                "%d unique policies; %.3g steps/s; %s\n",
                s.arch.c_str(), s.suckers, s.converged_episode > 0 ? std::to_string(s.converged_episode).c_str() : "(none)",
                s.attempts, s.best_velocity, p.best_count, s.best_half_mean, s.best_half_std, s.unique_policies,
                s.steps_per_second, folder->dir().c_str());
  }
  return kExitOk;
}

}  // namespace

void add_train_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<TrainOptions>();
  auto* sub = app.add_subcommand("train", "Learn a crawling policy (MODEL.md sections 5-6) and store the run in a folder");
  sub->add_option("--arch,-a", o->arch, "Architecture: distributed, hive, cc, cc-hive, central");
  sub->add_option("--out,-o", o->out, "Run folder (default runs/ARCH-nsN[-kK]-seedS)");
  sub->add_option("--config", o->config, "TOML file with [crawler] and [training] tables (options override it)");
  sub->add_option("--resume", o->resume, "Continue the interrupted run in this folder");
  sub->add_flag("--json", o->json, "Print one JSON summary on stdout");
  // Every [crawler] and [training] field is an option too (_ as -), from the field tables.
  add_field_options(sub, crawler_fields(), o->crawler);
  add_field_options(sub, train_fields(), o->training);
  sub->callback([o, &action] { action = [o] { return run_train(*o); }; });
}

}  // namespace crawlerlab::cli
