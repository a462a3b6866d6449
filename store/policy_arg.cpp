#include "store/policy_arg.h"

#include <filesystem>

#include "io/errors.h"
#include "learning/fixed_policies.h"
#include "learning/policy_controller.h"
#include "store/policy_file.h"
#include "store/run_folder.h"

namespace crawlerlab {

std::string policy_source(const std::string& arg, const std::string& option, Audience audience) {
  std::error_code ec;
  if (!std::filesystem::is_directory(arg, ec)) return arg;
  // A run folder: the RunFolder says whether it holds a finished run and where its policy is.
  const RunFolder run = RunFolder::open(arg, option);
  if (!run.complete())
    throw InputError(option + ": " + shown_path(audience, arg) + " " + run.incomplete_message(audience));
  return run.best_policy_path().string();
}

PolicyArg resolve_policy_arg(const std::string& name_or_path, const CrawlerParams& p, const std::string& option,
                             Audience audience) {
  if (auto fixed = make_fixed_policy(name_or_path, p)) return {std::move(fixed), std::nullopt};
  const std::string arg = policy_source(name_or_path, option, audience);
  if (is_policy_file(arg)) {
    GreedyPolicy policy = load_policy_file(arg, option).policy;
    // Captions and summaries name the architecture and the run (or file) it came from.
    const std::filesystem::path path(arg);
    const std::string source = path.filename() == "best_policy.json" && path.has_parent_path()
                                   ? path.parent_path().filename().string()
                                   : path.filename().string();
    const std::string label = std::string(arch_name(policy.spec.kind)) + " policy (" + source + ")";
    PolicyController played = make_policy_controller(policy, label, p);
    switch (played.error) {
      case PolicyMismatch::suckers:
        throw InputError(option + ": " + shown_path(audience, arg) + " " + played.message +
                         (audience == Audience::python ? " (suckers)" : " (--suckers)"));
      case PolicyMismatch::periodic: throw InputError(option + ": " + played.message);
      case PolicyMismatch::none: break;
    }
    return {std::move(played.controller), std::move(policy)};
  }
  std::string names;
  for (auto n : fixed_policy_names()) names += (names.empty() ? "" : ", ") + std::string(n);
  throw InputError(option + ": unknown policy '" + arg + "' (expected one of " + names + ", or a policy file)");
}

std::unique_ptr<Controller> make_policy_arg(const std::string& arg, const CrawlerParams& p, const std::string& option,
                                            Audience audience) {
  return resolve_policy_arg(arg, p, option, audience).controller;
}

}  // namespace crawlerlab
