// Fig. 2's data, computed without GL: a run's learning curve split into its training attempts
// and its policy-exploration phase, and where the plateau ended training.
#pragma once

#include <cmath>
#include <vector>

#include "learning/trainer.h"

namespace crawlerlab::cli {

// One stretch of the curve: a training attempt or the exploration phase.
struct CurveSegment {
  int attempt = 0;                     // 1, 2, ...: training attempt; 0: policy exploration
  std::vector<double> episode;         // x: episode counted over the whole run, from 1
  std::vector<std::vector<double>> g;  // per table, G at each episode
};

// A learning curve as Fig. 2 draws it.
struct Fig2Curve {
  std::vector<CurveSegment> segments;  // in curve order
  double plateau_episode = NAN;        // episodes before exploration began; NaN without exploration
  double g_min = INFINITY, g_max = -INFINITY;  // over every table and episode
  long long steps_per_episode = 0;     // of the first episode (0 for an empty curve)
};

// Splits `curve` (read_learning_curve) into Fig. 2's segments.
Fig2Curve fig2_curve(const std::vector<CurveRow>& curve);

}  // namespace crawlerlab::cli
