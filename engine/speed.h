// The reported crawling speed (docs/model.md, "Crawling speed"): one formula for evaluation, the lab and the scenes.
#pragma once

#include "engine/params.h"

namespace crawlerlab {

// Returns vbar = (CM_end - CM_start) / (steps dt) / x0, in x0 per unit time: the number on
// every figure (the paper's text calls it v/(x0 omega); its numbers are v/x0 in code units).
inline double crawling_speed(const CrawlerParams& p, double cm_start, double cm_end, long long steps) {
  return (cm_end - cm_start) / (static_cast<double>(steps) * p.dt) / length_scale(p);
}

}  // namespace crawlerlab
