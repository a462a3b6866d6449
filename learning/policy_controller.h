// Turning a learned policy into a controller for a given crawler: the checks that it can play
// that crawler, and the hive special case (a hive policy plays as one shared LocalPolicy, so it
// also runs on the periodic ring, whose suckers all have two springs).
#pragma once

#include <memory>
#include <string>

#include "engine/params.h"
#include "learning/controller.h"
#include "learning/greedy_policy.h"

namespace crawlerlab {

// Why a learned policy cannot play a crawler.
enum class PolicyMismatch { none, suckers, periodic };

// A learned policy made playable, or why it cannot play.
struct PolicyController {
  std::unique_ptr<Controller> controller;    // null unless error is none
  PolicyMismatch error = PolicyMismatch::none;
  // What is wrong: "is a policy for 5 suckers, the crawler has 12" (suckers), or "a distributed
  // policy has a tail and a head; it cannot play the periodic crawler" (periodic).
  std::string message;
};

// Returns the controller, named `label`, that plays `policy` on crawlers `p`, or the mismatch.
PolicyController make_policy_controller(GreedyPolicy policy, std::string label, const CrawlerParams& p);

}  // namespace crawlerlab
