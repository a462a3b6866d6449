// A deterministic learned policy: the greedy action of every row of every table of an
// architecture. It is what training stores each exploration episode, what policy files hold,
// and a controller that plays on any crawler of the same number of suckers.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "learning/architecture.h"
#include "learning/controller.h"
#include "learning/q_learner.h"

namespace crawlerlab {

struct GreedyPolicy {
  ArchSpec spec;
  std::vector<std::vector<std::uint32_t>> actions;  // [table][state] -> action

  bool operator==(const GreedyPolicy& o) const = default;
};

// The greedy policy of the learner's current tables.
GreedyPolicy greedy_policy(const QLearner& learner);
// Returns an empty string when `p` has the tables its spec implies, each action in range.
std::string validate(const GreedyPolicy& p);
// All actions concatenated table after table (one row of policies.npy).
std::vector<std::int32_t> flatten(const GreedyPolicy& p);
// Inverse of flatten; throws std::invalid_argument when the size does not match the spec.
GreedyPolicy unflatten(const ArchSpec& spec, const std::vector<std::int32_t>& flat);

// Plays a greedy policy.
class GreedyController : public Controller {
 public:
  // Throws std::invalid_argument when the policy is invalid.
  explicit GreedyController(GreedyPolicy policy, std::string name = "");
  // Observes with the policy's architecture, looks up each agent's action, actuates.
  void act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) override;
  std::string name() const override { return name_; }
  const GreedyPolicy& policy() const { return policy_; }

 private:
  GreedyPolicy policy_;
  std::string name_;
  std::unique_ptr<Architecture> arch_;
  std::vector<std::uint32_t> state_, action_;
};

}  // namespace crawlerlab
