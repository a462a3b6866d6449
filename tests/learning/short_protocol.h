// A short training protocol for tests: the same code paths as the paper's, fewer and shorter
// episodes. Episode lengths are multiples of 256, so every boundary can be checkpointed.
#pragma once

#include "learning/train_params.h"

namespace crawlerlab::testing {

inline TrainParams short_protocol(ArchKind kind, int suckers, int centers) {
  TrainParams p;
  p.arch = kind;
  p.centers = centers;
  p.crawler.suckers = suckers;
  p.seed = 42;
  p.schedule.episodes = 60;
  p.max_episodes = 90;
  p.max_attempts = 2;
  p.plateau.start = 60;
  p.plateau.window = 15;
  p.steps_per_episode = 512;
  p.retry_extra_steps = 256;
  p.exploration_episodes = 40;
  p.exploration_steps = 512;
  p.eval_steps = 2000;
  p.best_count = 20;
  p.checkpoint_seconds = 1e9;  // only when asked to stop
  return resolve(p);
}

}  // namespace crawlerlab::testing
