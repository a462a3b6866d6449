// The fixed baseline policies of docs/model.md, "Fixed policies".
#pragma once

#include <memory>
#include <string_view>
#include <vector>

#include "engine/params.h"
#include "learning/controller.h"
#include "learning/local_policy.h"

namespace crawlerlab {

// Names accepted by make_fixed_policy, in display order.
const std::vector<std::string_view>& fixed_policy_names();

// Returns the named policy for crawlers described by `p`, or nullptr for an unknown name.
std::unique_ptr<Controller> make_fixed_policy(std::string_view name, const CrawlerParams& p);

// The paper's pi_H: adhere in <-|<-, base|<-, <-|tip; idle otherwise.
StateActions reference_hive_actions();

// The `pulse` heuristic: inner suckers anchor one sucker per wavelength where the small-adhesion
// optimum puts it; tail and head follow reference-hive. On the periodic ring every sucker
// follows the pulse.
class PulsePolicy : public Controller {
 public:
  // Builds the pulse policy for crawlers described by `p`.
  explicit PulsePolicy(const CrawlerParams& p);
  // Anchors the inner sucker under the small-adhesion optimum at the step's start time.
  void act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) override;
  std::string name() const override { return "pulse"; }

 private:
  LocalPolicy ends_;
  double omega_, alpha_, k_;
  int wavelength_, waves_;
};

// Tail and head follow reference-hive (or, with all_random, not); the others adhere with
// probability 1/2 every step.
class RandomPolicy : public Controller {
 public:
  // `all_random`: every sucker random (`random`); else tail and head follow reference-hive (`semi-random`).
  RandomPolicy(bool all_random, int suckers);
  // Draws the random suckers' actions.
  void act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) override;
  std::string name() const override { return all_random_ ? "random" : "semi-random"; }

 private:
  bool all_random_;
  LocalPolicy ends_;
};

}  // namespace crawlerlab
