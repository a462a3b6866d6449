// Fig. 6's played policies (see fig6_data.h).
#include "ui/reproduce/fig6_data.h"

#include "engine/random.h"
#include "engine/theory.h"
#include "learning/evaluation.h"
#include "learning/parallel.h"
#include "learning/redundancy.h"
#include "learning/visits.h"

namespace crawlerlab::cli {

Fig6Data fig6_data(const CrawlerParams& crawler, const std::vector<std::pair<std::string, GreedyPolicy>>& policies,
                   std::uint64_t seed, int jobs) {
  // The random deterministic policy: one random action word per state of a single centre.
  const GreedyPolicy random_policy = random_greedy_policy({ArchKind::central, crawler.suckers, 1}, derive_seed(seed, 0xF166u));
  Fig6Data d;
  d.policies.resize(policies.size() + 1);
  parallel_for(static_cast<int>(d.policies.size()), jobs, [&](int i) {
    Fig6Policy& p = d.policies[static_cast<size_t>(i)];
    const bool random = i == static_cast<int>(policies.size());
    const GreedyPolicy& policy = random ? random_policy : policies[static_cast<size_t>(i)].second;
    p.label = random ? kRandomDeterministic : policies[static_cast<size_t>(i)].first;
    GreedyController c(policy, p.label);
    p.rec = std::make_unique<Recorder>(crawler.suckers, crawler.suckers - 1);
    EvalOptions eo;
    eo.recorder = p.rec.get();
    p.velocity = evaluate(crawler, c, eo).velocity;
    p.words = distinct_spring_words(*p.rec);
    p.band_velocity = compression_band_velocity(*p.rec, crawler.dt);
    p.band_velocity_in_time = compression_band_velocity_in_time(*p.rec, crawler.dt, wavelength_of(crawler));
  });
  d.cpg_velocity = cpg_phase_velocity(crawler);
  return d;
}

}  // namespace crawlerlab::cli
