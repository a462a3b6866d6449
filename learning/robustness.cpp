#include "learning/robustness.h"

#include <cmath>

#include "engine/random.h"
#include "learning/evaluation.h"

namespace crawlerlab {

SpeedStats speed_under_failures(const CrawlerParams& p, Controller& policy, int random_failures,
                                const std::vector<int>& persistent, const RobustnessOptions& opt) {
  std::vector<double> v;
  for (int j = 0; j < opt.seeds; ++j) {
    EvalOptions eo;
    eo.steps = opt.steps;
    eo.seed = derive_seed(opt.seed, static_cast<std::uint64_t>(j));
    eo.failures.random_count = random_failures;
    eo.failures.persistent = persistent;
    v.push_back(evaluate(p, policy, eo).velocity);
  }
  SpeedStats s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(s.std / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

SuckerImportance sucker_importance(const CrawlerParams& p, Controller& policy, const SpeedStats& intact,
                                   const RobustnessOptions& opt) {
  SuckerImportance r;
  for (int i = 0; i < p.suckers; ++i) {
    r.by_sucker.push_back(speed_under_failures(p, policy, 0, {i}, opt));
    r.drop.push_back(intact.mean != 0 ? 1.0 - r.by_sucker.back().mean / intact.mean : NAN);
  }
  for (size_t i = 1; i < r.drop.size(); ++i)
    if (r.drop[i] > r.drop[static_cast<size_t>(r.most_important)]) r.most_important = static_cast<int>(i);
  return r;
}

RobustnessReport analyse_robustness(const CrawlerParams& p, Controller& policy, const RobustnessOptions& opt) {
  RobustnessReport r;
  r.intact = speed_under_failures(p, policy, 0, {}, opt);
  for (int f = 0; f <= p.suckers; ++f) r.by_failures.push_back(f == 0 ? r.intact : speed_under_failures(p, policy, f, {}, opt));
  r.relative_one_failure = r.intact.mean != 0 ? r.by_failures[1].mean / r.intact.mean : 0.0;
  SuckerImportance s = sucker_importance(p, policy, r.intact, opt);
  r.by_sucker = std::move(s.by_sucker);
  // A policy that does not move loses nothing: its plots and tables show 0, not a gap.
  for (double d : s.drop) r.importance.push_back(r.intact.mean != 0 ? d : 0.0);
  r.most_important = s.most_important;
  r.head_drop = r.importance.back();
  return r;
}

}  // namespace crawlerlab
