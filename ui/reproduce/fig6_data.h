// Fig. 6's data, without GL: each policy played once with its trajectory recorded, the distinct
// global spring words it visits and the phase velocity of its compression bands.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/params.h"
#include "engine/recorder.h"
#include "learning/greedy_policy.h"

namespace crawlerlab::cli {

// Fig. 6 for one policy.
struct Fig6Policy {
  std::string label;
  double velocity = 0;
  std::size_t words = 0;           // distinct global spring words in the evaluation
  double band_velocity = NAN;      // springs per unit time, from spring to spring; NaN: no band travels
  double band_velocity_in_time = NAN;  // N / the mean interval between one spring's onsets
  std::unique_ptr<Recorder> rec;   // the whole evaluation, for the kymographs
};

// Fig. 6: the policies in order, then the random deterministic policy.
struct Fig6Data {
  std::vector<Fig6Policy> policies;
  double cpg_velocity = 0;         // omega N / (2 pi), what the bands should match
};

// The label of Fig. 6's random deterministic policy.
inline constexpr const char* kRandomDeterministic = "random deterministic";

// Plays each of `policies` (label, policy) and a random deterministic policy of a single centre
// (seeded from `seed`) on `crawler`, `jobs` at a time.
Fig6Data fig6_data(const CrawlerParams& crawler, const std::vector<std::pair<std::string, GreedyPolicy>>& policies,
                   std::uint64_t seed, int jobs);

}  // namespace crawlerlab::cli
