// The appendix's data, without GL: (B) the pulse policy's speed against N beside the
// small-adhesion theory, and (C) sucker importance at CPG periodicities N != Ns. (A), the
// periodic crawler against its travelling wave, is physics: engine/theory_check.h.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "learning/controller.h"
#include "learning/robustness.h"

namespace crawlerlab::cli {

// (B) The pulse policy on three crawlers at each N = Ns.
struct PulseTheory {
  struct Crawler {
    std::string name;                   // "periodic, eps = 1", ...
    std::vector<double> velocity;       // at each N
    size_t fastest = 0;                 // index of the fastest N
    std::vector<double> theory_n, theory_scaled;  // the theory's shape on a fine grid of N, scaled to the peak
  };
  std::vector<int> ns;
  std::vector<double> shape;            // w / sqrt(1 + w^4) at each N
  std::vector<Crawler> crawlers;        // periodic eps = 1, periodic eps = inf, finite eps = inf
  double theory_peak = 0;               // N_max = 2 pi sqrt(kappa / (omega zeta0))
};

// Evaluates the pulse policy at each of `ns` for `steps` steps, `jobs` evaluations at a time.
PulseTheory pulse_theory_data(const std::vector<int>& ns, long long steps, int jobs);

// (C) One policy to rate at one periodicity: made on demand, as fixed policies depend on N.
using PolicyMaker = std::function<std::unique_ptr<Controller>(const CrawlerParams&)>;

// (C) Speed drop when one sucker alone fails, for each policy at each periodicity.
struct PeriodicityImportance {
  std::vector<int> wavelengths;
  std::vector<std::string> policies;
  std::vector<SuckerImportance> cells;  // [w * policies + k]
  const SuckerImportance& at(size_t w, size_t k) const { return cells[w * policies.size() + k]; }
};

// Rates every policy (makers[w][k] at wavelengths[w]) on a `suckers` crawler, `jobs` at a time.
PeriodicityImportance periodicity_importance_data(int suckers, const std::vector<int>& wavelengths,
                                                  const std::vector<std::string>& policies,
                                                  const std::vector<std::vector<PolicyMaker>>& makers,
                                                  const RobustnessOptions& ro, int jobs);

}  // namespace crawlerlab::cli
