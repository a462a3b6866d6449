#include "learning/evaluation.h"

#include "io/clock.h"
#include "learning/rollout.h"

namespace crawlerlab {

EvalResult evaluate(const CrawlerParams& p, Controller& controller, const EvalOptions& opt) {
  Rollout rollout(p, controller, opt.failures, opt.seed);
  rollout.set_recorder(opt.recorder);
  rollout.equilibrate(opt.equilibration);

  EvalResult r;
  r.cm_start = rollout.crawler().center_of_mass();
  const double t0 = now_seconds();
  rollout.run(opt.steps);
  r.seconds = now_seconds() - t0;
  r.cm_end = rollout.crawler().center_of_mass();
  r.steps = opt.steps;
  r.velocity = crawling_speed(p, r.cm_start, r.cm_end, opt.steps);
  return r;
}

}  // namespace crawlerlab
