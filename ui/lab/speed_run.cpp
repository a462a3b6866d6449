#include "ui/lab/speed_run.h"

#include <algorithm>

#include "engine/speed.h"
#include "io/clock.h"

namespace crawlerlab::lab {

SpeedRun::SpeedRun(LabState& state, long long steps) : steps_(steps) {
  state.reset();
  cm_start_ = state.crawler().center_of_mass();
}

bool SpeedRun::advance(LabState& state, double seconds) {
  // Steps between two looks at the clock: a fraction of a millisecond.
  constexpr long long kBlock = 256;
  const double start = now_seconds();
  while (!done()) {
    const long long n = std::min(kBlock, steps_ - done_);
    for (long long k = 0; k < n; ++k) state.step();
    done_ += n;
    if (now_seconds() - start >= seconds) break;
  }
  seconds_ += now_seconds() - start;
  if (done()) velocity_ = crawling_speed(state.crawler().params(), cm_start_, state.crawler().center_of_mass(), steps_);
  return done();
}

}  // namespace crawlerlab::lab
