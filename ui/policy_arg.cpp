#include "ui/policy_arg.h"

#include "learning/fixed_policies.h"
#include "ui/cli.h"

namespace crawlerlab::cli {

std::unique_ptr<Controller> make_policy_arg(const std::string& arg, const CrawlerParams& p, const std::string& option) {
  if (auto fixed = make_fixed_policy(arg, p)) return fixed;
  std::string names;
  for (auto n : fixed_policy_names()) names += (names.empty() ? "" : ", ") + std::string(n);
  throw UsageError(option + ": unknown policy '" + arg + "' (expected one of " + names + ", or a policy file)");
}

}  // namespace crawlerlab::cli
