// `crawlerlab simulate`: play a policy on a crawler and report its speed.
#include <chrono>
#include <cmath>
#include <memory>

#include <nlohmann/json.hpp>

#include "io/atomic_file.h"
#include "store/recording.h"
#include "engine/recorder.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "ui/cli.h"
#include "ui/field_options.h"
#include "store/config_toml.h"
#include "store/policy_arg.h"

namespace crawlerlab::cli {

namespace {

// 10^13 steps: about a week at the engine's speed; anything longer is a typo.
constexpr long long kMaxSteps = 10'000'000'000'000LL;
constexpr double kMaxRecordingBytes = 8e9;

struct SimulateOptions {
  GivenFields crawler;  // [crawler] fields given as options
  std::string policy = "reference-hive";
  long long steps = 20000;
  std::uint64_t seed = 1;
  int fail = 0;
  bool fail_given = false;
  std::vector<int> fail_sucker;
  std::string out;
  bool json = false;
};

int run_simulate(const SimulateOptions& o) {
  CrawlerParams p;
  apply_given(o.crawler, crawler_fields(), p);
  require_valid(validate(p));
  if (o.steps < 1 || o.steps > kMaxSteps)
    throw UsageError("--steps: must be in 1.." + std::to_string(kMaxSteps) + " (got " + std::to_string(o.steps) + ")");
  // A recording lives in memory until it is written: sized before anything runs.
  const double record_bytes =
      static_cast<double>(o.steps) * static_cast<double>(Recorder::bytes_per_step(p.suckers, spring_count(p)));
  if (!o.out.empty() && record_bytes > kMaxRecordingBytes)
    throw UsageError("--steps: recording " + std::to_string(o.steps) + " steps for --out needs " +
                     std::to_string(static_cast<long long>(record_bytes / 1e9)) + " GB of memory (at most " +
                     std::to_string(static_cast<long long>(kMaxRecordingBytes / 1e9)) +
                     " GB); record fewer steps, or leave out --out");
  FailureSpec failures;
  if (o.fail_given && o.fail < 0) throw UsageError("--fail: must be >= 0 (got " + std::to_string(o.fail) + ")");
  require_distinct(o.fail_sucker, "--fail-sucker");
  if (o.fail_given) failures.random_count = o.fail;
  failures.persistent = o.fail_sucker;
  if (auto err = validate(failures, p.suckers); !err.empty())
    throw UsageError((o.fail_given ? "--fail: " : "--fail-sucker: ") + err);
  auto policy = make_policy_arg(o.policy, p, "--policy");
  if (!o.out.empty()) check_output_dir(o.out);

  Recorder recorder(p.suckers, spring_count(p));
  if (!o.out.empty()) recorder.reserve(static_cast<std::size_t>(o.steps));
  EvalOptions eo;
  eo.steps = o.steps;
  eo.seed = o.seed;
  eo.failures = failures;
  if (!o.out.empty()) eo.recorder = &recorder;
  const EvalResult r = evaluate(p, *policy, eo);
  const double sps = r.seconds > 0 ? static_cast<double>(r.steps) / r.seconds : 0.0;

  nlohmann::json j = {
      {"suckers", p.suckers},
      {"wavelength", wavelength_of(p)},
      {"policy", policy->name()},
      {"steps", r.steps},
      {"equilibration_steps", p.equilibration_steps},
      {"seed", o.seed},
      {"dynamics", p.periodic ? "periodic" : (p.mass > 0 ? "damped" : "overdamped")},
      {"velocity", r.velocity},
      {"cm_start", r.cm_start},
      {"cm_end", r.cm_end},
      {"steps_per_second", sps},
      {"failing_random", failures.random_count},
      {"failing_suckers", failures.persistent},
  };
  if (!o.out.empty()) {
    NewFiles made;  // a write that fails (a full disk) removes the files written before it
    const std::filesystem::path dir = o.out;
    toml::table cfg{{"command", "simulate"},
                    {"policy", o.policy},
                    {"steps", o.steps},
                    {"fail", failures.random_count},
                    {"crawler", to_toml(p)}};
    insert_u64(cfg, "seed", o.seed);
    toml::array persistent;
    for (int i : failures.persistent) persistent.push_back(i);
    cfg.insert("fail_sucker", persistent);
    write_file_atomic(dir / "config.toml", toml_text(cfg));
    write_recording(dir, recorder);
    write_json(dir / "summary.json", j);
    made.keep();
  }
  if (o.json) {
    print_json(j);
  } else {
    std::printf("policy %s, %d suckers, %lld steps: velocity %.10g (x0 per unit time), %.3g steps/s\n",
                policy->name().c_str(), p.suckers, r.steps, r.velocity, sps);
    if (!o.out.empty()) std::printf("wrote %s/{config.toml,summary.json,trajectory.csv,*.npy}\n", o.out.c_str());
  }
  return kExitOk;
}

}  // namespace

void add_simulate_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<SimulateOptions>();
  auto* sub = app.add_subcommand("simulate", "Play a policy on a crawler (1000 idle steps, then --steps) and print its speed");
  sub->add_option("--policy,-p", o->policy,
                  "Fixed policy (reference-hive, reference-hive-hat, pulse, semi-random, random, idle) or a policy file")
      ->capture_default_str();
  sub->add_option("--steps", o->steps, "Measured steps after equilibration [1.." + std::to_string(kMaxSteps) + "]")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Random seed (random policies, failures) [0..2^64-1]")
      ->check(seed_text())
      ->capture_default_str();
  // Every [crawler] field is an option (--suckers, --wavelength, --periodic, --mass, ...).
  add_field_options(sub, crawler_fields(), o->crawler);
  auto* fail = sub->add_option("--fail", o->fail, "Number of random failing suckers, redrawn every step [0..--suckers]");
  sub->add_option("--fail-sucker", o->fail_sucker,
                  "Index of a persistently failing sucker (repeatable, each once) [0..--suckers - 1]")
      ->excludes(fail);
  sub->add_option("--out,-o", o->out, "Folder for config.toml, summary.json, trajectory.csv and NPY matrices")
      ->check(non_empty_path());
  sub->add_flag("--json", o->json, "Print one JSON object on stdout");
  sub->callback([o, sub, &action] {
    o->fail_given = sub->count("--fail") > 0;
    action = [o] { return run_simulate(*o); };
  });
}

}  // namespace crawlerlab::cli
