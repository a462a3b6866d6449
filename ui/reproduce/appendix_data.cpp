// The appendix's pulse and periodicity analyses (see appendix_data.h).
#include "ui/reproduce/appendix_data.h"

#include <algorithm>
#include <cmath>

#include "engine/theory.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/parallel.h"
#include "ui/reproduce/fig3_data.h"

namespace crawlerlab::cli {

PulseTheory pulse_theory_data(const std::vector<int>& ns, long long steps, int jobs) {
  const std::vector<double> eps = {1.0, INFINITY};
  std::vector<double> v(ns.size() * eps.size()), finite(ns.size());
  parallel_for(static_cast<int>(v.size() + ns.size()), jobs, [&](int job) {
    CrawlerParams p;
    EvalOptions opt;
    opt.steps = steps;
    if (job < static_cast<int>(v.size())) {
      p.suckers = ns[static_cast<size_t>(job) / eps.size()];
      p.periodic = true;
      p.adhesion_eps = eps[static_cast<size_t>(job) % eps.size()];
      PulsePolicy pulse(p);
      v[static_cast<size_t>(job)] = evaluate(p, pulse, opt).velocity;
    } else {
      const size_t i = static_cast<size_t>(job) - v.size();
      p.suckers = ns[i];
      PulsePolicy pulse(p);
      finite[i] = evaluate(p, pulse, opt).velocity;
    }
  });
  PulseTheory t;
  t.ns = ns;
  for (int n : ns) {
    CrawlerParams p;
    p.suckers = n;
    t.shape.push_back(small_adhesion_speed_shape(p));
  }
  t.theory_peak = small_adhesion_optimal_wavelength(CrawlerParams{});
  const char* names[] = {"periodic, eps = 1", "periodic, eps = inf", "finite, eps = inf"};
  for (int k = 0; k < 3; ++k) {
    PulseTheory::Crawler c;
    c.name = names[k];
    for (size_t i = 0; i < ns.size(); ++i) c.velocity.push_back(k < 2 ? v[2 * i + static_cast<size_t>(k)] : finite[i]);
    c.fastest = argmax(c.velocity);
    // The theory is smooth in N: sample it on a fine grid, scaled so its peak meets the simulation's.
    double fine_max = 0;
    for (int j = 0; j <= 200; ++j) {
      const double n = ns.front() + (ns.back() - ns.front()) * j / 200.0;
      c.theory_n.push_back(n);
      c.theory_scaled.push_back(small_adhesion_speed_shape(CrawlerParams{}, n));
      fine_max = std::max(fine_max, c.theory_scaled.back());
    }
    for (double& s : c.theory_scaled) s *= c.velocity[c.fastest] / fine_max;
    t.crawlers.push_back(std::move(c));
  }
  return t;
}

PeriodicityImportance periodicity_importance_data(int suckers, const std::vector<int>& wavelengths,
                                                  const std::vector<std::string>& policies,
                                                  const std::vector<std::vector<PolicyMaker>>& makers,
                                                  const RobustnessOptions& ro, int jobs) {
  PeriodicityImportance d;
  d.wavelengths = wavelengths;
  d.policies = policies;
  d.cells.resize(wavelengths.size() * policies.size());
  parallel_for(static_cast<int>(d.cells.size()), jobs, [&](int job) {
    const size_t w = static_cast<size_t>(job) / policies.size(), k = static_cast<size_t>(job) % policies.size();
    CrawlerParams p;
    p.suckers = suckers;
    p.wavelength = wavelengths[w];
    const std::unique_ptr<Controller> policy = makers[w][k](p);
    const SpeedStats intact = speed_under_failures(p, *policy, 0, {}, ro);
    d.cells[static_cast<size_t>(job)] = sucker_importance(p, *policy, intact, ro);
  });
  return d;
}

}  // namespace crawlerlab::cli
