#include "learning/evaluation.h"

#include <chrono>
#include <vector>

namespace crawlerlab {

double crawling_speed(const CrawlerParams& p, double cm_start, double cm_end, long long steps) {
  return (cm_end - cm_start) / (static_cast<double>(steps) * p.dt) / length_scale(p);
}

EvalResult evaluate(const CrawlerParams& p, Controller& controller, const EvalOptions& opt) {
  Crawler crawler(p);
  Rng rng(opt.seed);
  FailureInjector failures(opt.failures, p.suckers);
  std::vector<std::uint8_t> adhesion(static_cast<size_t>(p.suckers), 0);
  crawler.idle_steps(opt.equilibration >= 0 ? opt.equilibration : p.equilibration_steps);

  EvalResult r;
  r.cm_start = crawler.center_of_mass();
  const auto t0 = std::chrono::steady_clock::now();
  for (long long s = 0; s < opt.steps; ++s) {
    controller.act(crawler, rng, adhesion);
    failures.apply(adhesion, rng);
    crawler.step(adhesion);
    if (opt.recorder) opt.recorder->record(crawler, failures.failing());
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.cm_end = crawler.center_of_mass();
  r.steps = opt.steps;
  r.velocity = crawling_speed(p, r.cm_start, r.cm_end, opt.steps);
  return r;
}

}  // namespace crawlerlab
