// `crawlerlab simulate`'s protocol for what the lab is set to play: a fresh crawler of the lab's
// settings, the equilibration, then S steps of the same policy (and random failures) as
// `simulate --policy P --suckers N --steps S [--fail F]` with its default seed, and vbar over
// them (learning/evaluation.h). Stepped in slices, so that a page keeps drawing while it runs as
// fast as the engine goes; the browser's steps=S link compares the page's engine with the native one.
#pragma once

#include <memory>

#include "learning/rollout.h"
#include "ui/lab/lab_state.h"

namespace crawlerlab::lab {

class SpeedRun {
 public:
  // simulate's default seed (random policies and failures).
  static constexpr std::uint64_t kSeed = 1;

  // Measures `steps` steps of the fixed policy or policy file that `s` plays, with `fail`
  // random failing suckers; throws InputError for a training controller or a bad policy.
  SpeedRun(const LabSettings& s, int fail, long long steps);

  // Plays on for about `seconds` of wall time (whole blocks of steps); true once all are played.
  bool advance(double seconds);

  bool done() const { return done_ == steps_; }
  long long steps() const { return steps_; }
  long long steps_done() const { return done_; }
  // vbar over the steps (x0 per unit time), once done(); the wall seconds the steps took.
  double velocity() const { return velocity_; }
  double seconds() const { return seconds_; }

 private:
  CrawlerParams params_;
  std::unique_ptr<Controller> controller_;
  std::unique_ptr<Rollout> rollout_;
  long long steps_, done_ = 0;
  double cm_start_ = 0, velocity_ = 0, seconds_ = 0;
};

}  // namespace crawlerlab::lab
