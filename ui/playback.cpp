#include "ui/playback.h"

#include <filesystem>

#include "ui/cli.h"
#include "ui/policy_arg.h"

namespace crawlerlab::cli {

namespace {

std::unique_ptr<Controller> resolve(const PlaybackSpec& s, const std::string& where) {
  // Before anything indexes the suckers: a failing sucker outside the crawler is bad input.
  if (auto err = validate(s.failures, s.params.suckers); !err.empty()) throw UsageError(where + "fail-sucker: " + err);
  if (s.run.empty()) return make_policy_arg(s.policy, s.params, where + "policy");
  if (!std::filesystem::is_directory(s.run))
    throw UsageError(where + "run: no training run folder '" + s.run + "'" +
                     (s.train_command.empty() ? "" : "; create it with: " + s.train_command));
  // A run folder resolves like a policy file: policy_arg knows the run layout.
  return make_policy_arg(s.run, s.params, where + "run");
}

}  // namespace

Playback::Playback(const PlaybackSpec& spec, const std::string& where)
    : recorder_(spec.params.suckers, spring_count(spec.params)),
      rollout_(spec.params, resolve(spec, where), spec.failures, spec.seed) {
  caption_ = spec.caption.empty() ? policy_name() + ", Ns = " + std::to_string(spec.params.suckers) : spec.caption;
  rollout_.set_recorder(&recorder_);
  rollout_.equilibrate();
}

}  // namespace crawlerlab::cli

#include <CLI/CLI.hpp>

#include "ui/field_options.h"

namespace crawlerlab::cli {

void add_playback_options(CLI::App* sub, PlaybackSpec& s) {
  sub->add_option("--policy,-p", s.policy,
                  "Fixed policy (reference-hive, reference-hive-hat, pulse, semi-random, random, idle) or a policy file")
      ->capture_default_str();
  auto* policy = sub->get_option("--policy");
  sub->add_option("--run", s.run, "Training run folder: play its best policy (not with --policy)")->excludes(policy);
  add_field_options_into(sub, crawler_fields(), s.params, {"suckers", "wavelength"});
  sub->add_option("--seed", s.seed, "Random seed (random policies, failures), 0..2^64-1")->check(seed_text())->capture_default_str();
  sub->add_option("--fail-sucker", s.failures.persistent,
                  "Index of a persistently failing sucker, 0..suckers-1 (repeatable, each index once)");
}

void prepare_output_file(const std::filesystem::path& out, const std::string& option, const std::string& extension) {
  if (out.empty()) throw UsageError(option + ": an output file is required");
  if (out.extension() != extension) throw UsageError(option + ": expected a " + extension + " file (got " + out.string() + ")");
  check_output_file(out, option);
}

}  // namespace crawlerlab::cli
