#include "ui/playback_options.h"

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

}  // namespace crawlerlab::cli
