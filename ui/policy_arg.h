// Resolving a --policy argument: a fixed policy name, a stored policy file, or a training run
// folder (which plays its best_policy.json).
#pragma once

#include <memory>
#include <string>

#include "engine/params.h"
#include "learning/controller.h"

namespace crawlerlab::cli {

// Returns `arg`, or for a training run folder the path of its best_policy.json; throws
// UsageError naming `option` for a folder that holds no finished run.
std::string policy_source(const std::string& arg, const std::string& option);

// Returns the controller named by `arg` for crawlers `p`; throws UsageError naming `option`.
std::unique_ptr<Controller> make_policy_arg(const std::string& arg, const CrawlerParams& p, const std::string& option);

}  // namespace crawlerlab::cli
