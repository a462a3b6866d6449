// Progress of one invocation of a sweep: how many of its runs are done, trained, complete
// already, failed or running, and an ETA from the runs it trained so far.
#pragma once

#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "io/clock.h"
#include "runner/sweep_run.h"
#include "store/sweep_grid.h"

namespace crawlerlab {

// Progress of one invocation: counts, and an ETA from the runs it trained so far.
//
// The ETA learns seconds per unit of run_cost for each kind of run, since run_cost misjudges
// kinds differently: it counts every sucker-step alike and retries by their mean chance, and
// seeds in lanes share one process. A kind is an architecture and its table's shape (suckers a
// centre); a kind not trained yet takes its architecture's rate, or that of every run trained
// so far. A run's time is its process's slot time over the runs that shared it.
class SweepTally {
 public:
  // Tracks the runs `mine` of `g` (the ones this invocation is to do), trained `slots` processes
  // at a time; `clock` gives seconds.
  SweepTally(const SweepGrid& g, const std::vector<int>& mine, int slots,
             std::function<double()> clock = now_seconds);
  // Records runs handed out together to one process (a run handed out again, with no outcome
  // in between, counts once), and the outcome of one.
  void started(const std::vector<int>& runs);
  void finished(int run, const RunOutcome& o);
  // "sweep: 3/8 runs (2 trained, 1 already complete), 0 failed, 2 running | ETA 1m05s".
  std::string line() const;
  // Seconds until every run is done, by the rates learnt so far; negative before any run trained.
  double eta_seconds() const;
  int failed() const { return failed_; }
  int trained() const { return trained_; }
  int running() const { return running_; }
  // True once every run has been handed out: no start follows an outcome any more.
  bool all_started() const { return handed_out_ >= total_; }

 private:
  struct Rate {
    double seconds = 0, cost = 0;
  };
  // A run's architecture and its table's shape (the architecture and suckers a centre), as keys
  // of rate_.
  std::pair<int, int> kind_of(int run) const;

  const SweepGrid& g_;
  int slots_ = 1;
  std::function<double()> clock_;
  int total_ = 0, trained_ = 0, complete_ = 0, failed_ = 0, running_ = 0, handed_out_ = 0;
  std::set<int> left_;                           // runs not finished
  std::map<int, std::pair<double, int>> share_;  // running runs: start time, runs in their process
  std::map<int, Rate> rate_;                     // per architecture and per shape, over the runs trained
  Rate all_;
};

}  // namespace crawlerlab
