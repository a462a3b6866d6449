// What a policy does, state by state (paper Figs. 4e and 6): visit frequency and adhesion
// probability per sucker and named local state, distinct global spring words, and the phase
// velocity of the compression bands in the spring kymograph.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/recorder.h"

namespace crawlerlab {

// Per sucker (rows) and named state (8 columns, engine/local_state.h order).
struct VisitMap {
  int suckers = 0;
  std::vector<double> frequency;      // suckers x 8: fraction of steps sucker i was in state s
  std::vector<double> adhesion_prob;  // suckers x 8: P(adhere | sucker i in state s); NaN if never visited
};

// Whether sucker i of `suckers` can be in named state s at all: inner states only inside the
// open crawler, tail states only at sucker 0, head states only at the last; on the ring every
// sucker is inner.
bool can_be_in_state(int suckers, int i, int s, bool ring = false);

// Visit map of a recorded trajectory. The state of step t is the observation the policy acted
// on, i.e. the spring bits recorded at step t-1 (the first step is skipped).
VisitMap visit_map(const Recorder& rec, bool ring = false);

// Number of distinct global spring words (all spring bits at once) in the recording.
std::size_t distinct_spring_words(const Recorder& rec);

// Phase velocity of the compression bands, in springs per unit time: the mean delay between a
// spring's compression onset (bit 1 -> 0) and the next onset of its right neighbour. NaN when
// no band travels. Compare with the CPG's omega N / (2 pi).
double compression_band_velocity(const Recorder& rec, double dt);

// The same velocity measured in time: N divided by the mean interval between successive
// compression onsets of one spring (a band per wavelength of N springs passes each spring once a
// period), over every spring. It needs no band to reach the next spring, so it reads a
// pattern that repeats in time even where the front is ragged. NaN when no spring is
// compressed twice.
double compression_band_velocity_in_time(const Recorder& rec, double dt, int wavelength);

}  // namespace crawlerlab
