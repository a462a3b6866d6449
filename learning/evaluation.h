// Playing a controller on a fresh crawler and measuring its crawling speed vbar (docs/model.md,
// "Crawling speed" and "Evaluation").
#pragma once

#include <cstdint>

#include "engine/failures.h"
#include "engine/params.h"
#include "engine/recorder.h"
#include "engine/speed.h"
#include "learning/controller.h"

namespace crawlerlab {

// How to play a controller: the defaults of docs/model.md, "Evaluation".
struct EvalOptions {
  long long steps = 20000;        // measured steps after equilibration
  int equilibration = -1;         // idle steps before; -1 = params.equilibration_steps
  std::uint64_t seed = 0;         // for random policies and failures
  FailureSpec failures;           // suckers replaced by random actions
  Recorder* recorder = nullptr;   // if set, records every measured step
};

// Outcome of one evaluation.
struct EvalResult {
  double velocity = 0;            // vbar = (CM_end - CM_start) / (steps dt) / x0
  double cm_start = 0, cm_end = 0;
  long long steps = 0;
  double seconds = 0;             // wall time of the measured steps
};

// Plays `controller` on a fresh crawler (a Rollout): idle equilibration, then `steps`
// controlled steps; vbar is crawling_speed() (engine/speed.h).
EvalResult evaluate(const CrawlerParams& p, Controller& controller, const EvalOptions& opt = {});

}  // namespace crawlerlab
