// Fig. 4's robustness and visit maps (see fig4_data.h).
#include "ui/reproduce/fig4_data.h"

#include "engine/recorder.h"
#include "learning/evaluation.h"
#include "learning/parallel.h"

namespace crawlerlab::cli {

std::vector<Fig4Policy> fig4_data(const std::vector<LabelledPolicy>& policies, int seeds, std::uint64_t seed, int jobs) {
  std::vector<Fig4Policy> out(policies.size());
  parallel_for(static_cast<int>(policies.size()), jobs, [&](int i) {
    const LabelledPolicy& lp = policies[static_cast<size_t>(i)];
    Fig4Policy& f = out[static_cast<size_t>(i)];
    f.label = lp.label;
    RobustnessOptions ro;
    ro.seeds = seeds;
    ro.seed = seed;
    GreedyController c(lp.policy, lp.label);
    f.robust = analyse_robustness(lp.crawler, c, ro);
    Recorder rec(lp.crawler.suckers, lp.crawler.suckers - 1);
    EvalOptions eo;
    eo.recorder = &rec;
    evaluate(lp.crawler, c, eo);
    f.visits = visit_map(rec);
  });
  return out;
}

}  // namespace crawlerlab::cli
