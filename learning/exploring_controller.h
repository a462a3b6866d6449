// What the learner does while it trains, for the lab's "show: exploring" switch: the current
// greedy policy with each agent taking a uniformly random action with probability epsilon
// (the epsilon-greedy rule of docs/model.md, "Q-learning"), drawn from the display crawler's
// own random stream. The lab's default is the greedy policy alone: what has been learned.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "learning/architecture.h"
#include "learning/controller.h"
#include "learning/greedy_policy.h"

namespace crawlerlab {

class ExploringController : public Controller {
 public:
  // Plays `policy` with exploration rate `epsilon` in [0, 1]; throws std::invalid_argument
  // when the policy is invalid.
  ExploringController(GreedyPolicy policy, double epsilon);
  // Observes as the architecture does; each agent explores with probability epsilon.
  void act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) override;
  // "hive exploring (epsilon 0.62)".
  std::string name() const override;
  // The greedy policy under the random actions.
  const GreedyPolicy& policy() const { return policy_; }
  // The exploration rate it plays with.
  double epsilon() const { return epsilon_; }

 private:
  GreedyPolicy policy_;
  double epsilon_;
  std::unique_ptr<Architecture> arch_;
  std::vector<std::uint32_t> state_, action_;
};

}  // namespace crawlerlab
