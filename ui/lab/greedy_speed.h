// The speed curve of a live training run: the greedy policy of each episode played on a fresh
// crawler by the evaluation protocol (docs/model.md, "Crawling speed": 1000 idle steps, then
// 20000 greedy steps), eight policies at a time in SIMD lanes (learning/lane_evaluation.h), on
// a worker thread of its own so that neither training nor the window waits for it (or, without
// threads, one batch per frame: workers.h). A greedy
// policy draws no random numbers, so an unchanged policy keeps its speed and is not played
// again; when episodes come faster than it measures, it measures the newest and skips the rest.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "engine/params.h"
#include "learning/greedy_policy.h"
#include "ui/lab/workers.h"

namespace crawlerlab::lab {

// One point of the curve: the greedy policy after episode `episode` (0-based, counted over
// the whole run) crawls at `vbar` (x0 per zeta0/kappa; NaN when the crawler became unstable).
struct SpeedPoint {
  int episode = 0;
  double vbar = 0;
};

class GreedySpeedEvaluator {
 public:
  // Measured steps per policy: evaluate()'s default, so a point is what `crawlerlab eval` says.
  static constexpr long long kSteps = 20000;
  // Policies waiting beyond this are dropped, oldest first.
  static constexpr int kMaxPending = 16;
  // Without a thread: at most one batch (a lane group's 21000 steps, milliseconds) per this many
  // seconds, so that the frames keep their rate while a run trains.
  static constexpr double kPumpInterval = 0.25;

  // Receives each batch of new points, in episode order, on the worker thread (or in pump()).
  using Publish = std::function<void(std::vector<SpeedPoint>)>;

  // Measures greedy policies of crawlers `p`, handing the points to `publish`, on a thread of
  // its own or, in WorkerMode::frame_slices, when pump() is called.
  GreedySpeedEvaluator(const CrawlerParams& p, Publish publish, WorkerMode mode = platform_worker_mode());
  // Stops the worker after the batch it is measuring.
  ~GreedySpeedEvaluator();
  GreedySpeedEvaluator(const GreedySpeedEvaluator&) = delete;
  GreedySpeedEvaluator& operator=(const GreedySpeedEvaluator&) = delete;

  // Queues the greedy policy at the end of episode `episode`.
  void submit(int episode, GreedyPolicy policy);
  // Without a thread: measures what is queued (one lane group at most), unless it measured less
  // than kPumpInterval ago; true if it measured. Does nothing with a thread.
  bool pump();

 private:
  void work();
  // Measures a batch taken off the queue and publishes its points.
  void measure(const std::deque<std::pair<int, GreedyPolicy>>& batch);
  // The speed of an already measured policy equal to `p`, if any.
  const double* cached(const GreedyPolicy& p) const;

  CrawlerParams params_;
  Publish publish_;
  WorkerMode mode_;
  double last_pump_ = -1e9;  // frame_slices: when pump() last measured
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<std::pair<int, GreedyPolicy>> pending_;
  bool stop_ = false;
  std::deque<std::pair<GreedyPolicy, double>> cache_;  // worker only; the latest distinct policies
  std::thread worker_;
};

}  // namespace crawlerlab::lab
