#include "learning/exploring_controller.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

namespace crawlerlab {

ExploringController::ExploringController(GreedyPolicy policy, double epsilon)
    : policy_(std::move(policy)), epsilon_(std::clamp(epsilon, 0.0, 1.0)) {
  if (auto err = validate(policy_); !err.empty()) throw std::invalid_argument(err);
  arch_ = make_architecture(policy_.spec);
  state_.assign(static_cast<size_t>(arch_->agents()), 0);
  action_ = state_;
}

void ExploringController::act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) {
  arch_->observe(c.spring_bits(), state_);
  for (int g = 0; g < arch_->agents(); ++g) {
    const auto t = static_cast<size_t>(arch_->table_of(g));
    const auto s = static_cast<size_t>(g);
    // One uniform draw per agent, a second only when it explores: the learner's rule.
    action_[s] = rng.uniform() < epsilon_ ? static_cast<std::uint32_t>(rng.below(arch_->tables()[t].actions))
                                          : policy_.actions[t][state_[s]];
  }
  arch_->actuate(action_, adhesion);
}

std::string ExploringController::name() const {
  char eps[32];
  std::snprintf(eps, sizeof eps, "%.3g", epsilon_);
  return std::string(arch_name(policy_.spec.kind)) + " exploring (epsilon " + eps + ")";
}

}  // namespace crawlerlab
