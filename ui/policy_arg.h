// Resolving a --policy argument: a fixed policy name or a stored policy file.
#pragma once

#include <memory>
#include <string>

#include "engine/params.h"
#include "learning/controller.h"

namespace crawlerlab::cli {

// Returns the controller named by `arg` for crawlers `p`; throws UsageError naming `option`.
std::unique_ptr<Controller> make_policy_arg(const std::string& arg, const CrawlerParams& p, const std::string& option);

}  // namespace crawlerlab::cli
