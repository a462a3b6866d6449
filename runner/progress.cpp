#include "runner/progress.h"

#include <algorithm>
#include <cstdio>

#include "io/clock.h"

namespace crawlerlab {

SweepTally::SweepTally(const SweepGrid& g, const std::vector<int>& mine) : g_(g), total_(static_cast<int>(mine.size())) {
  for (int r : mine) cost_left_ += g.runs[static_cast<size_t>(r)].cost;
  start_ = now_seconds();
}

void SweepTally::started(int) {
  ++running_;
  ++handed_out_;
}

void SweepTally::finished(int run, const RunOutcome& o) {
  if (running_ > 0) --running_;
  const double cost = g_.runs[static_cast<size_t>(run)].cost;
  cost_left_ -= cost;
  switch (o.result) {
    case RunOutcome::Result::trained: ++trained_; cost_trained_ += cost; break;
    case RunOutcome::Result::complete: ++complete_; break;
    case RunOutcome::Result::failed: ++failed_; break;
    default: break;
  }
}

std::string SweepTally::line() const {
  char eta[64] = "ETA after the first run";
  if (trained_ + complete_ + failed_ == total_) {
    std::snprintf(eta, sizeof eta, "all done");
  } else if (cost_trained_ > 0) {
    // Seconds per unit of expected cost so far, times the cost still ahead.
    const double s = (now_seconds() - start_) / cost_trained_ * std::max(0.0, cost_left_);
    if (s >= 3600) std::snprintf(eta, sizeof eta, "ETA %dh%02dm", static_cast<int>(s / 3600), static_cast<int>(s / 60) % 60);
    else if (s >= 60) std::snprintf(eta, sizeof eta, "ETA %dm%02ds", static_cast<int>(s / 60), static_cast<int>(s) % 60);
    else std::snprintf(eta, sizeof eta, "ETA %.0fs", s);
  }
  char buf[256];
  std::snprintf(buf, sizeof buf, "sweep: %d/%d runs (%d trained, %d already complete), %d failed, %d running | %s",
                trained_ + complete_ + failed_, total_, trained_, complete_, failed_, running_, eta);
  return buf;
}

}  // namespace crawlerlab
