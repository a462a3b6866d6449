#include "learning/policy_controller.h"

#include "learning/local_policy.h"

namespace crawlerlab {

PolicyController make_policy_controller(GreedyPolicy policy, std::string label, const CrawlerParams& p) {
  PolicyController r;
  if (policy.spec.suckers != p.suckers) {
    r.error = PolicyMismatch::suckers;
    r.message = "is a policy for " + std::to_string(policy.spec.suckers) + " suckers, the crawler has " +
                std::to_string(p.suckers);
    return r;
  }
  if (p.periodic && policy.spec.kind == ArchKind::distributed) {
    r.error = PolicyMismatch::periodic;
    r.message = "a distributed policy has a tail and a head; it cannot play the periodic crawler";
    return r;
  }
  if (policy.spec.kind == ArchKind::hive) {
    // Played as a shared local policy, which also knows the periodic crawler's ring states.
    StateActions shared{};
    for (int st = 0; st < kNamedStates; ++st)
      shared[static_cast<std::size_t>(st)] = static_cast<std::uint8_t>(policy.actions[0][static_cast<std::size_t>(st)]);
    r.controller = std::make_unique<LocalPolicy>(std::move(label), shared, p.suckers);
    return r;
  }
  r.controller = std::make_unique<GreedyController>(std::move(policy), std::move(label));
  return r;
}

}  // namespace crawlerlab
