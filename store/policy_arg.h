// Resolving a --policy argument: a fixed policy name, a stored policy file, or a training run
// folder (which plays its best_policy.json). Turning a learned policy into a controller is
// learning's (learning/policy_controller.h); this file resolves names and paths (run folders
// and policy files are store's) and turns the mismatches into messages naming the option.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "engine/params.h"
#include "learning/controller.h"
#include "learning/greedy_policy.h"
#include "store/audience.h"

namespace crawlerlab {

// A resolved --policy argument.
struct PolicyArg {
  std::unique_ptr<Controller> controller;
  std::optional<GreedyPolicy> learned;  // the policy file's policy, when it came from one
};

// Returns `arg`, or for a training run folder the path of its best_policy.json; throws
// InputError naming `option` for a folder that holds no finished run (what to do with it in the
// words of `audience`).
std::string policy_source(const std::string& arg, const std::string& option, Audience audience = Audience::cli);

// Resolves `arg` for crawlers `p`, reading a policy file once; throws InputError naming `option`.
PolicyArg resolve_policy_arg(const std::string& arg, const CrawlerParams& p, const std::string& option,
                             Audience audience = Audience::cli);

// Returns the controller named by `arg` for crawlers `p`; throws InputError naming `option`.
std::unique_ptr<Controller> make_policy_arg(const std::string& arg, const CrawlerParams& p, const std::string& option,
                                            Audience audience = Audience::cli);

}  // namespace crawlerlab
