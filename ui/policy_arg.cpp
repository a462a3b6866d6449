#include "ui/policy_arg.h"

#include <filesystem>

#include "learning/fixed_policies.h"
#include "learning/greedy_policy.h"
#include "ui/cli.h"
#include "store/policy_file.h"

namespace crawlerlab::cli {

std::string policy_source(const std::string& arg, const std::string& option) {
  std::error_code ec;
  if (!std::filesystem::is_directory(arg, ec)) return arg;
  const auto best = std::filesystem::path(arg) / "best_policy.json";
  if (!std::filesystem::is_regular_file(best, ec))
    throw UsageError(option + ": " + arg + " is a folder without best_policy.json (not a finished training run)");
  return best.string();
}

std::unique_ptr<Controller> make_policy_arg(const std::string& name_or_path, const CrawlerParams& p,
                                            const std::string& option) {
  if (auto fixed = make_fixed_policy(name_or_path, p)) return fixed;
  const std::string arg = policy_source(name_or_path, option);
  if (is_policy_file(arg)) {
    PolicyFile f = load_policy_file(arg, option);
    // Captions and summaries name the architecture and the run (or file) it came from.
    const std::filesystem::path path(arg);
    const std::string source = path.filename() == "best_policy.json" && path.has_parent_path()
                                   ? path.parent_path().filename().string()
                                   : path.filename().string();
    const std::string label = std::string(arch_name(f.policy.spec.kind)) + " policy (" + source + ")";
    if (f.policy.spec.suckers != p.suckers)
      throw UsageError(option + ": " + arg + " is a policy for " + std::to_string(f.policy.spec.suckers) +
                       " suckers, the crawler has " + std::to_string(p.suckers) + " (--suckers)");
    if (p.periodic && f.policy.spec.kind == ArchKind::distributed)
      throw UsageError(option + ": a distributed policy has a tail and a head; it cannot play the periodic crawler");
    if (f.policy.spec.kind == ArchKind::hive) {
      // Played as a shared local policy, which also knows the periodic crawler's ring states.
      StateActions shared{};
      for (int st = 0; st < kNamedStates; ++st) shared[static_cast<size_t>(st)] = static_cast<std::uint8_t>(f.policy.actions[0][static_cast<size_t>(st)]);
      return std::make_unique<LocalPolicy>(label, shared, p.suckers);
    }
    return std::make_unique<GreedyController>(std::move(f.policy), label);
  }
  std::string names;
  for (auto n : fixed_policy_names()) names += (names.empty() ? "" : ", ") + std::string(n);
  throw UsageError(option + ": unknown policy '" + arg + "' (expected one of " + names + ", or a policy file)");
}

}  // namespace crawlerlab::cli
