// Progress of one invocation of a sweep: how many of its runs are done, trained, complete
// already, failed or running, and an ETA from the cost of the runs it trained so far.
#pragma once

#include <string>
#include <vector>

#include "runner/sweep_run.h"
#include "store/sweep_grid.h"

namespace crawlerlab {

// Progress of one invocation: counts, and an ETA from the runs it trained so far.
class SweepTally {
 public:
  // Tracks the runs `mine` of `g` (the ones this invocation is to do).
  SweepTally(const SweepGrid& g, const std::vector<int>& mine);
  // Records a handed-out run and the outcome of one.
  void started(int run);
  void finished(int run, const RunOutcome& o);
  // "sweep: 3/8 runs (2 trained, 1 already complete), 0 failed, 2 running | ETA 1m05s".
  std::string line() const;
  int failed() const { return failed_; }
  int trained() const { return trained_; }
  int running() const { return running_; }
  // True once every run has been handed out: no start follows an outcome any more.
  bool all_started() const { return handed_out_ >= total_; }

 private:
  const SweepGrid& g_;
  int total_ = 0, trained_ = 0, complete_ = 0, failed_ = 0, running_ = 0, handed_out_ = 0;
  double cost_left_ = 0, cost_trained_ = 0, start_ = 0;
};

}  // namespace crawlerlab
