// `crawlerlab simulate`'s protocol played by the lab on the crawler it shows: from a reset
// (initial condition, then the equilibration), S steps of the lab's controller, then vbar over
// them (engine/speed.h). Stepped in slices so that the screen keeps drawing while it runs; the
// browser's steps=S link uses it to compare the page's engine with the native one.
#pragma once

#include "ui/lab/lab_state.h"

namespace crawlerlab::lab {

class SpeedRun {
 public:
  // Measures `steps` steps of `state`, which it resets now (failures and forced suckers set
  // after this constructor play along).
  SpeedRun(LabState& state, long long steps);

  // Plays on for about `seconds` of wall time (whole blocks of steps); true once all are played.
  bool advance(LabState& state, double seconds);

  bool done() const { return done_ == steps_; }
  long long steps() const { return steps_; }
  long long steps_done() const { return done_; }
  // vbar over the steps (x0 per unit time), once done(); the wall seconds the steps took.
  double velocity() const { return velocity_; }
  double seconds() const { return seconds_; }

 private:
  long long steps_, done_ = 0;
  double cm_start_ = 0, velocity_ = 0, seconds_ = 0;
};

}  // namespace crawlerlab::lab
