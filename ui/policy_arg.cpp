#include "ui/policy_arg.h"

#include "learning/fixed_policies.h"
#include "learning/greedy_policy.h"
#include "ui/cli.h"
#include "ui/policy_file.h"

namespace crawlerlab::cli {

std::unique_ptr<Controller> make_policy_arg(const std::string& arg, const CrawlerParams& p, const std::string& option) {
  if (auto fixed = make_fixed_policy(arg, p)) return fixed;
  if (is_policy_file(arg)) {
    PolicyFile f = load_policy_file(arg, option);
    if (f.policy.spec.suckers != p.suckers)
      throw UsageError(option + ": " + arg + " is a policy for " + std::to_string(f.policy.spec.suckers) +
                       " suckers, the crawler has " + std::to_string(p.suckers) + " (--suckers)");
    if (p.periodic && f.policy.spec.kind == ArchKind::distributed)
      throw UsageError(option + ": a distributed policy has a tail and a head; it cannot play the periodic crawler");
    if (f.policy.spec.kind == ArchKind::hive) {
      // Played as a shared local policy, which also knows the periodic crawler's ring states.
      StateActions shared{};
      for (int st = 0; st < kNamedStates; ++st) shared[static_cast<size_t>(st)] = static_cast<std::uint8_t>(f.policy.actions[0][static_cast<size_t>(st)]);
      return std::make_unique<LocalPolicy>(arg, shared, p.suckers);
    }
    return std::make_unique<GreedyController>(std::move(f.policy), arg);
  }
  std::string names;
  for (auto n : fixed_policy_names()) names += (names.empty() ? "" : ", ") + std::string(n);
  throw UsageError(option + ": unknown policy '" + arg + "' (expected one of " + names + ", or a policy file)");
}

}  // namespace crawlerlab::cli
