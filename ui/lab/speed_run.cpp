#include "ui/lab/speed_run.h"

#include <algorithm>

#include "engine/speed.h"
#include "io/clock.h"
#include "io/errors.h"
#include "store/policy_arg.h"

namespace crawlerlab::lab {

SpeedRun::SpeedRun(const LabSettings& s, int fail, long long steps) : params_(crawler_params(s)), steps_(steps) {
  if (s.controller == ControllerKind::train) throw InputError("steps: plays a policy, not a training run");
  const std::string policy = s.controller == ControllerKind::fixed ? s.fixed_policy : s.policy_path;
  controller_ = make_policy_arg(policy, params_, "policy");
  FailureSpec failures;
  failures.random_count = fail;
  // As evaluate() plays it: the same crawler, equilibration and seed give the same bits.
  rollout_ = std::make_unique<Rollout>(params_, *controller_, failures, kSeed);
  rollout_->equilibrate();
  cm_start_ = rollout_->crawler().center_of_mass();
}

bool SpeedRun::advance(double seconds) {
  // Steps between two looks at the clock: about a millisecond.
  constexpr long long kBlock = 4096;
  const double start = now_seconds();
  while (!done()) {
    const long long n = std::min(kBlock, steps_ - done_);
    rollout_->run(n);
    done_ += n;
    if (now_seconds() - start >= seconds) break;
  }
  seconds_ += now_seconds() - start;
  if (done()) velocity_ = crawling_speed(params_, cm_start_, rollout_->crawler().center_of_mass(), steps_);
  return done();
}

}  // namespace crawlerlab::lab
