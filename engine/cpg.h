// The central pattern generator: rest lengths l_k(t) = x0 + a sin(omega t - k_wave (k+1)).
#pragma once

#include <vector>

#include "engine/params.h"

namespace crawlerlab {

// Rest lengths of all springs, advanced by one complex rotation per step instead of one sin per
// spring. The rotation is re-synchronised from the exact time every `kResync` steps, which keeps
// every rest length within 1e-12 of direct evaluation (tested).
class Cpg {
 public:
  static constexpr int kResync = 256;

  // Builds the CPG for `springs` springs of the crawler described by `p`.
  Cpg(const CrawlerParams& p, int springs);

  // Sets the phase to time t and fills the rest lengths.
  void set_time(double t);
  // Advances the phase from t to t_new = t + dt (t_new is the caller's accumulated time).
  void advance(double t_new);

  // Rest length of every spring at the current time.
  const double* rest_lengths() const { return rest_.data(); }
  // Rest length of spring k computed directly with sin (reference for tests).
  double direct_rest_length(int k, double t) const;

 private:
  void fill();
  double x0_, a_, omega_, kw_;
  double cos_wt_ = 1, sin_wt_ = 0, cos_step_, sin_step_;
  int since_sync_ = 0;
  std::vector<double> cos_phi_, sin_phi_, rest_;
};

}  // namespace crawlerlab
