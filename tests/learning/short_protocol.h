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

// Episodes longer than the chunks a training pauses between (70 000 steps, > 256 CPG
// re-synchronisations), and few of them: a pause, and the stop hook it polls, falls inside an
// episode. resolve() the parameters after.
inline void long_episodes(TrainParams& p) {
  p.steps_per_episode = 70000;
  p.retry_extra_steps = 3000;
  p.schedule.episodes = 3;
  p.max_episodes = 5;
  p.plateau.start = 3;
  p.plateau.window = 2;
}

}  // namespace crawlerlab::testing
