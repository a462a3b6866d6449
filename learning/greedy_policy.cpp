#include "learning/greedy_policy.h"

#include <stdexcept>

namespace crawlerlab {

GreedyPolicy greedy_policy(const QLearner& learner) {
  GreedyPolicy p;
  p.spec = learner.architecture().spec();
  for (const auto& t : learner.tables()) {
    std::vector<std::uint32_t> row(t.states());
    for (std::uint32_t s = 0; s < t.states(); ++s) row[s] = t.greedy(s);
    p.actions.push_back(std::move(row));
  }
  return p;
}

std::string validate(const GreedyPolicy& p) {
  if (auto err = validate(p.spec); !err.empty()) return err.message;
  const auto shapes = table_shapes(p.spec);
  if (p.actions.size() != shapes.size())
    return "tables: expected " + std::to_string(shapes.size()) + " tables, found " + std::to_string(p.actions.size());
  for (size_t t = 0; t < shapes.size(); ++t) {
    if (p.actions[t].size() != shapes[t].states)
      return "tables[" + std::to_string(t) + "]: expected " + std::to_string(shapes[t].states) + " states";
    for (auto a : p.actions[t])
      if (a >= shapes[t].actions) return "tables[" + std::to_string(t) + "]: action out of range";
  }
  return {};
}

std::vector<std::int32_t> flatten(const GreedyPolicy& p) {
  std::vector<std::int32_t> flat;
  for (const auto& t : p.actions)
    for (auto a : t) flat.push_back(static_cast<std::int32_t>(a));
  return flat;
}

GreedyPolicy unflatten(const ArchSpec& spec, const std::vector<std::int32_t>& flat) {
  GreedyPolicy p;
  p.spec = spec;
  size_t k = 0;
  for (const auto& shape : table_shapes(spec)) {
    if (k + shape.states > flat.size()) throw std::invalid_argument("policy row too short for its architecture");
    std::vector<std::uint32_t> row;
    for (std::uint32_t s = 0; s < shape.states; ++s) row.push_back(static_cast<std::uint32_t>(flat[k++]));
    p.actions.push_back(std::move(row));
  }
  if (k != flat.size()) throw std::invalid_argument("policy row too long for its architecture");
  if (auto err = validate(p); !err.empty()) throw std::invalid_argument(err);
  return p;
}

GreedyController::GreedyController(GreedyPolicy policy, std::string name)
    : policy_(std::move(policy)), name_(name.empty() ? std::string(arch_name(policy_.spec.kind)) : std::move(name)) {
  if (auto err = validate(policy_); !err.empty()) throw std::invalid_argument(err);
  arch_ = make_architecture(policy_.spec);
  state_.assign(static_cast<size_t>(arch_->agents()), 0);
  action_ = state_;
}

void GreedyController::act(const Crawler& c, Rng&, std::span<std::uint8_t> adhesion) {
  arch_->observe(c.spring_bits(), state_);
  for (int g = 0; g < arch_->agents(); ++g)
    action_[static_cast<size_t>(g)] = policy_.actions[static_cast<size_t>(arch_->table_of(g))][state_[static_cast<size_t>(g)]];
  arch_->actuate(action_, adhesion);
}

}  // namespace crawlerlab
