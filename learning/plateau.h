// The plateau test of docs/model.md, "Training protocol", on a curve of G (one value per episode):
// d = |mean(last window) - mean(previous window)| / mean(last window), rounded to `decimals`
// decimals; a plateau when d <= threshold, tested from episode `start` on.
#pragma once

#include <span>

namespace crawlerlab {

struct PlateauParams {
  int start = 1000;         // first episode at which the test runs
  int window = 100;         // episodes per mean
  double threshold = 0.01;  // central: 0.005
  int decimals = 2;         // d is rounded before the comparison, as in the paper's code
};

// d of the last 2 windows of `g` (g[0] is episode 1), rounded; +infinity when too short.
double plateau_distance(std::span<const double> g, const PlateauParams& p);
// True when the curve has reached episode p.start and its rounded d is <= p.threshold.
bool at_plateau(std::span<const double> g, const PlateauParams& p);

}  // namespace crawlerlab
