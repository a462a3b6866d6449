#include "runner/progress.h"

#include <algorithm>
#include <cstdio>
#include <utility>

namespace crawlerlab {

SweepTally::SweepTally(const SweepGrid& g, const std::vector<int>& mine, int slots, std::function<double()> clock)
    : g_(g), slots_(std::max(1, slots)), clock_(std::move(clock)), total_(static_cast<int>(mine.size())),
      left_(mine.begin(), mine.end()) {}

std::pair<int, int> SweepTally::kind_of(int run) const {
  const ArchSpec s = g_.runs[static_cast<size_t>(run)].params.spec();
  const int arch = static_cast<int>(s.kind) + 1;
  // Sucker agents' tables do not grow with Ns; a centre's table grows with its suckers.
  const int per_centre = has_centers(s.kind) ? s.suckers / std::max(1, s.centers) : 1;
  return {arch, arch * 64 + per_centre};
}

void SweepTally::started(const std::vector<int>& runs) {
  const double t = clock_();
  for (int r : runs) {
    // A run handed out again with no outcome (another invocation held it) is counted once.
    if (!share_.count(r)) {
      ++running_;
      ++handed_out_;
    }
    share_[r] = {t, static_cast<int>(runs.size())};
  }
}

void SweepTally::finished(int run, const RunOutcome& o) {
  if (running_ > 0) --running_;
  const double cost = g_.runs[static_cast<size_t>(run)].cost;
  left_.erase(run);
  const auto s = share_.find(run);
  if (o.result == RunOutcome::Result::trained && s != share_.end()) {
    const double seconds = (clock_() - s->second.first) / s->second.second;
    const auto [arch, shape] = kind_of(run);
    for (Rate* r : {&rate_[shape], &rate_[arch], &all_}) {
      r->seconds += seconds;
      r->cost += cost;
    }
  }
  if (s != share_.end()) share_.erase(s);
  switch (o.result) {
    case RunOutcome::Result::trained: ++trained_; break;
    case RunOutcome::Result::complete: ++complete_; break;
    case RunOutcome::Result::failed: ++failed_; break;
    default: break;
  }
}

double SweepTally::eta_seconds() const {
  if (all_.cost <= 0) return -1;
  const double now = clock_();
  double work = 0;  // slot-seconds ahead
  for (int run : left_) {
    const double cost = g_.runs[static_cast<size_t>(run)].cost;
    const auto [arch, shape] = kind_of(run);
    auto k = rate_.find(shape);
    if (k == rate_.end()) k = rate_.find(arch);
    const Rate& r = k != rate_.end() ? k->second : all_;
    double w = cost * r.seconds / r.cost;
    // A running run's slot time so far is behind it (a run past its estimate is nearly done).
    if (const auto s = share_.find(run); s != share_.end()) w = std::max(0.0, w - (now - s->second.first) / s->second.second);
    work += w;
  }
  return work / slots_;
}

std::string SweepTally::line() const {
  char eta[64] = "ETA after the first run";
  if (trained_ + complete_ + failed_ == total_) {
    std::snprintf(eta, sizeof eta, "all done");
  } else if (const double s = eta_seconds(); s >= 0) {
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
