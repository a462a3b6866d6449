// `crawlerlab train`: learn a policy with one architecture and the protocol of MODEL.md
// section 6, writing a resumable run folder. Parsing and composition only; the protocol is
// learning/trainer.h.
#include <csignal>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <optional>
#include <unistd.h>

#include "io/atomic_file.h"
#include "learning/fixed_policies.h"
#include "learning/trainer.h"
#include "ui/cli.h"
#include "ui/config.h"
#include "ui/policy_file.h"
#include "ui/train_config.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

struct TrainOptions {
  std::string arch;
  std::optional<int> suckers, centers, wavelength, equilibration;
  std::optional<double> dt, mass, adhesion;
  std::optional<std::uint64_t> seed;
  std::string out, config, resume;
  bool json = false;
  std::map<std::string, std::string> overrides;  // field -> command-line text
};

// Set by SIGINT, read by the trainer at episode boundaries. A signal handler can only reach a
// variable of static storage, hence this one file-local flag.
volatile std::sig_atomic_t g_interrupted = 0;
extern "C" void on_sigint(int) { g_interrupted = 1; }

void require_valid_train(const TrainParams& p) {
  const std::string err = validate(p);
  if (err.empty()) return;
  const std::string field = err.substr(0, err.find(' '));
  const auto& opts = train_options();
  const auto it = opts.find(field);
  throw UsageError((it != opts.end() ? it->second : "training." + field) + ": " + err);
}

TrainParams params_from_options(const TrainOptions& o) {
  TrainParams p;
  if (!o.config.empty()) apply_train_document(parse_toml_file(o.config, "--config"), p, "--config " + o.config);
  if (!o.arch.empty()) {
    const auto kind = arch_from_name(o.arch);
    if (!kind) throw UsageError("--arch: unknown architecture '" + o.arch + "' (expected distributed, hive, cc, cc-hive or central)");
    p.arch.kind = *kind;
  } else if (o.config.empty()) {
    throw UsageError("--arch: required (distributed, hive, cc, cc-hive or central)");
  }
  if (o.suckers) p.crawler.suckers = *o.suckers;
  if (o.wavelength) p.crawler.wavelength = *o.wavelength;
  if (o.equilibration) p.crawler.equilibration_steps = *o.equilibration;
  if (o.dt) p.crawler.dt = *o.dt;
  if (o.mass) p.crawler.mass = *o.mass;
  if (o.adhesion) p.crawler.adhesion_eps = *o.adhesion;
  if (o.seed) p.seed = *o.seed;
  if (o.centers) {
    if (!has_centers(p.arch.kind)) throw UsageError("--centers: only for cc, cc-hive and central");
    p.arch.centers = *o.centers;
  } else if ((p.arch.kind == ArchKind::cc || p.arch.kind == ArchKind::cc_hive) && o.config.empty()) {
    throw UsageError("--centers: required for " + std::string(arch_name(p.arch.kind)));
  }
  if (p.arch.kind == ArchKind::central && p.arch.centers != 1 && o.centers)
    throw UsageError("--centers: central has one centre (use cc --centers K)");
  for (auto& [field, value] : o.overrides) {
    std::string opt = "--" + field;
    for (auto& c : opt)
      if (c == '_') c = '-';
    apply_override(p, field, value, opt);
  }
  require_valid(p.crawler, crawler_options());
  p = resolve(p);
  require_valid_train(p);
  return p;
}

std::string default_out(const TrainParams& p) {
  std::string name = "runs/" + std::string(arch_name(p.arch.kind)) + "-ns" + std::to_string(p.crawler.suckers);
  if (p.arch.kind == ArchKind::cc || p.arch.kind == ArchKind::cc_hive) name += "-k" + std::to_string(p.arch.centers);
  return name + "-seed" + std::to_string(p.seed);
}

std::string format_duration(double s) {
  char buf[64];
  if (s >= 3600) std::snprintf(buf, sizeof buf, "%dh%02dm", static_cast<int>(s / 3600), static_cast<int>(std::fmod(s, 3600) / 60));
  else if (s >= 60) std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s / 60), static_cast<int>(std::fmod(s, 60)));
  else std::snprintf(buf, sizeof buf, "%.0fs", s);
  return buf;
}

nlohmann::json summary_json(const Trainer& t, const fs::path& dir, double wall) {
  const TrainParams& p = t.params();
  const PolicySet& set = t.policies();
  const auto& ps = set.policies();
  const int best = set.best(), frequent = set.most_frequent();
  const BestStats stats = best_stats(set, p.best_count);
  nlohmann::json j;
  j["arch"] = std::string(arch_name(p.arch.kind));
  j["suckers"] = p.crawler.suckers;
  j["centers"] = p.arch.centers;
  j["seed"] = p.seed;
  j["converged"] = t.converged_episode() > 0;
  j["converged_episode"] = t.converged_episode() > 0 ? nlohmann::json(t.converged_episode()) : nlohmann::json(nullptr);
  j["attempts"] = t.attempts();
  j["steps_per_episode"] = t.curve().empty() ? 0 : t.curve().front().steps;
  long long final_steps = 0;
  for (const auto& r : t.curve())
    if (r.phase == TrainPhase::training) final_steps = r.steps;
  j["final_steps_per_episode"] = final_steps;
  j["stored_policies"] = set.total();
  j["unique_policies"] = ps.size();
  j["best_policy_id"] = best;
  j["best_velocity"] = ps[static_cast<size_t>(best)].velocity;
  j["best_multiplicity"] = ps[static_cast<size_t>(best)].multiplicity;
  j["best_policy"] = policy_json(ps[static_cast<size_t>(best)].policy, ps[static_cast<size_t>(best)].velocity);
  j["most_frequent_policy_id"] = frequent;
  j["most_frequent_multiplicity"] = ps[static_cast<size_t>(frequent)].multiplicity;
  j["most_frequent_velocity"] = ps[static_cast<size_t>(frequent)].velocity;
  j["best_half_count"] = stats.count;
  j["best_half_mean"] = stats.mean;
  j["best_half_std"] = stats.std;
  j["learning_steps"] = t.learning_steps();
  j["learning_seconds"] = t.learning_seconds();
  j["steps_per_second"] = t.learning_seconds() > 0 ? static_cast<double>(t.learning_steps()) / t.learning_seconds() : 0.0;
  j["wall_seconds"] = wall;
  j["out"] = dir.string();
  return j;
}

int run_train(const TrainOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  TrainParams p;
  fs::path dir;
  std::unique_ptr<Trainer> trainer;
  if (!o.resume.empty()) {
    // Everything comes from the run folder; only --json may accompany --resume.
    if (!o.arch.empty() || o.suckers || o.centers || o.seed || !o.out.empty() || !o.config.empty() || !o.overrides.empty() ||
        o.wavelength || o.equilibration || o.dt || o.mass || o.adhesion)
      throw UsageError("--resume: takes the run's parameters from its config.toml; give no other option but --json");
    dir = o.resume;
    if (!fs::is_regular_file(dir / "checkpoint.bin")) {
      if (fs::is_regular_file(dir / "summary.json")) throw UsageError("--resume: " + dir.string() + " holds a completed run");
      throw UsageError("--resume: " + dir.string() + " holds no checkpoint.bin");
    }
    apply_train_document(parse_toml_file(dir / "config.toml", "--resume"), p, "--resume " + (dir / "config.toml").string());
    require_valid(p.crawler, crawler_options());
    p = resolve(p);
    require_valid_train(p);
    try {
      trainer = Trainer::resume(p, dir);
    } catch (const FileError& e) {
      throw UsageError(std::string("--resume: ") + e.what());
    }
  } else {
    p = params_from_options(o);
    dir = o.out.empty() ? fs::path(default_out(p)) : fs::path(o.out);
    std::error_code ec;
    if (fs::exists(dir / "checkpoint.bin", ec) || fs::exists(dir / "summary.json", ec))
      throw UsageError("--out: " + dir.string() + " already holds a run (continue it with --resume, or choose another --out)");
    // Everything is validated before the folder is made: bad input leaves nothing behind.
    make_output_dir(dir);
    write_file_atomic(dir / "config.toml", toml_text(train_config_document(p)));
    trainer = std::make_unique<Trainer>(p, dir);
  }

  // A terminal gets a live line; logs, pipes and --json runs one line every few seconds.
  Progress progress(false, o.json);
  TrainHooks hooks;
  hooks.should_stop = [] { return g_interrupted != 0; };
  hooks.on_episode = [&](const EpisodeInfo& info) {
    const CurveRow& r = *info.row;
    double g = 0;
    for (double v : r.g) g += v;
    g /= static_cast<double>(r.g.size());
    char line[256];
    std::snprintf(line, sizeof line, "%s %s ep %d (attempt %d) eps %.4f alpha %.4f G %.6g%s | %.3g steps/s, ETA %s",
                  std::string(arch_name(p.arch.kind)).c_str(), r.phase == TrainPhase::training ? "train" : "explore",
                  r.episode, r.attempt, r.epsilon, r.alpha, g,
                  info.frozen_tables ? (" frozen " + std::to_string(info.frozen_tables) + "/" + std::to_string(info.tables)).c_str() : "",
                  info.steps_per_second, format_duration(info.eta_seconds).c_str());
    progress.update(line);
  };
  g_interrupted = 0;
  auto previous = std::signal(SIGINT, on_sigint);
  TrainStatus status;
  try {
    status = trainer->run(hooks);
  } catch (...) {
    std::signal(SIGINT, previous);
    throw;
  }
  std::signal(SIGINT, previous);
  if (status == TrainStatus::interrupted) {
    progress.done("interrupted: checkpoint written; continue with: crawlerlab train --resume " + dir.string());
    return 130;  // the shell's code for a run stopped by SIGINT
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& ps = trainer->policies().policies();
  const auto& best = ps[static_cast<size_t>(trainer->policies().best())];
  write_json(dir / "best_policy.json", policy_json(best.policy, best.velocity, &p.crawler));
  nlohmann::json j = summary_json(*trainer, dir, wall);
  write_json(dir / "summary.json", j);
  progress.done("done: " + std::to_string(ps.size()) + " unique policies, best velocity " + std::to_string(best.velocity));
  if (o.json) {
    print_json(j);
  } else {
    std::printf("%s on %d suckers: converged at episode %s after %d attempt(s); best velocity %.10g, best-%d mean %.6g +- %.3g; "
                "%zu unique policies; %.3g steps/s; %s\n",
                std::string(arch_name(p.arch.kind)).c_str(), p.crawler.suckers,
                trainer->converged_episode() > 0 ? std::to_string(trainer->converged_episode()).c_str() : "(none)",
                trainer->attempts(), best.velocity, p.best_count, j["best_half_mean"].get<double>(),
                j["best_half_std"].get<double>(), ps.size(), j["steps_per_second"].get<double>(), dir.c_str());
  }
  return kExitOk;
}

}  // namespace

void add_train_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<TrainOptions>();
  auto* sub = app.add_subcommand("train", "Learn a crawling policy (MODEL.md sections 5-6) and store the run in a folder");
  sub->add_option("--arch,-a", o->arch, "Architecture: distributed, hive, cc, cc-hive, central");
  sub->add_option("--suckers,-n", o->suckers, "Number of suckers Ns (default 12)");
  sub->add_option("--centers,-k", o->centers, "Control centres K (cc, cc-hive; must divide Ns)");
  sub->add_option("--seed", o->seed, "The run's one random seed (default 1)");
  sub->add_option("--out,-o", o->out, "Run folder (default runs/ARCH-nsN[-kK]-seedS)");
  sub->add_option("--config", o->config, "TOML file with [crawler] and [training] tables (options override it)");
  sub->add_option("--resume", o->resume, "Continue the interrupted run in this folder");
  sub->add_flag("--json", o->json, "Print one JSON summary on stdout");
  sub->add_option("--wavelength", o->wavelength, "CPG periodicity N in suckers (default: Ns)");
  sub->add_option("--dt", o->dt, "Time step");
  sub->add_option("--mass", o->mass, "Sucker mass m (0 = overdamped)");
  sub->add_option("--adhesion", o->adhesion, "Finite adhesion eps (default inf)");
  sub->add_option("--equilibration", o->equilibration, "Idle steps before evaluating a policy");
  for (const std::string& field : train_field_names()) {
    std::string opt = "--" + field;
    for (auto& c : opt)
      if (c == '_') c = '-';
    sub->add_option_function<std::string>(opt, [o, field](const std::string& v) { o->overrides[field] = v; },
                                          "Training parameter " + field + " (see [training] in config.toml)");
  }
  sub->callback([o, &action] { action = [o] { return run_train(*o); }; });
}

}  // namespace crawlerlab::cli
