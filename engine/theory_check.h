// The simulator against engine/theory.h (paper Appendix A): adhesion-free crawlers, simulated,
// beside the travelling waves that theory predicts for them.
#pragma once

#include <vector>

#include "engine/params.h"

namespace crawlerlab {

// The head of a crawler, simulated and predicted, over whole CPG periods after its transient.
struct HeadTrace {
  std::vector<double> t;           // time of each step
  std::vector<double> simulated;   // head position about its mean, in x0
  std::vector<double> exact;       // the exact discrete travelling wave (ring_wave_discrete), in x0
  std::vector<double> continuum;   // the continuum formula (ring_wave_continuum), in x0
  double worst_exact = 0;          // max |simulated - exact|
  double worst_continuum = 0;      // max |simulated - continuum|
  double amplitude_ratio = 0;      // |U exact| / |U continuum|
};

// Idles the adhesion-free ring `p` for `settle_steps`, then records its head for `periods` CPG
// periods against the travelling waves of the ring.
HeadTrace periodic_head_trace(const CrawlerParams& p, int settle_steps, int periods);

// Idles the adhesion-free crawler `p` (open or ring) for `settle_steps`, then returns the largest
// deviation of any sucker, over one CPG period, from its exact steady state
// (steady_state_amplitudes), in x0.
double steady_state_deviation(const CrawlerParams& p, int settle_steps);

}  // namespace crawlerlab
