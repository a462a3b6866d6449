// Greedy policies evaluated eight at a time, one per lane of a CrawlerLanes (engine/
// crawler_lanes.h): the same vbar, bit for bit, as evaluate() with a GreedyController on each,
// since a greedy policy draws no random numbers and every lane steps as a Crawler does.
#pragma once

#include <span>
#include <vector>

#include "engine/params.h"
#include "learning/greedy_policy.h"

namespace crawlerlab {

// vbar of each policy (all of one architecture and Ns = p.suckers): `equilibration` idle
// steps (-1: p.equilibration_steps), then `steps` greedy steps; throws std::invalid_argument
// for a policy that does not fit `p`, NumericalInstability as evaluate() does.
std::vector<double> evaluate_greedy_lanes(const CrawlerParams& p, std::span<const GreedyPolicy* const> policies,
                                          long long steps, int equilibration = -1);

}  // namespace crawlerlab
