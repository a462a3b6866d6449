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

RobustnessReport analyse_robustness(const CrawlerParams& p, Controller& policy, const RobustnessOptions& opt) {
  RobustnessReport r;
  r.intact = speed_under_failures(p, policy, 0, {}, opt);
  for (int f = 0; f <= p.suckers; ++f) r.by_failures.push_back(f == 0 ? r.intact : speed_under_failures(p, policy, f, {}, opt));
  r.relative_one_failure = r.intact.mean != 0 ? r.by_failures[1].mean / r.intact.mean : 0.0;
  double best = -INFINITY;
  for (int i = 0; i < p.suckers; ++i) {
    r.by_sucker.push_back(speed_under_failures(p, policy, 0, {i}, opt));
    const double drop = r.intact.mean != 0 ? 1.0 - r.by_sucker.back().mean / r.intact.mean : 0.0;
    r.importance.push_back(drop);
    if (drop > best) {
      best = drop;
      r.most_important = i;
    }
  }
  r.head_drop = r.importance.back();
  return r;
}

}  // namespace crawlerlab
