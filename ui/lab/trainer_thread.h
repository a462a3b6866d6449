// Live training for the lab: the training protocol (learning/trainer.h) on a worker thread, so
// the window keeps drawing at its frame rate. After every episode the worker publishes a
// snapshot (curve of G, epsilon, alpha, where attempts and exploration begin, the current greedy
// policy) under a mutex and hands the greedy policy to a GreedySpeedEvaluator, whose points join
// the snapshot as they come; the render thread copies it when its version changes. Pausing
// holds the worker at the next episode boundary. Without threads (workers.h), pump() plays the
// protocol in slices of the frame loop instead, with the same snapshots.
#pragma once

#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "learning/greedy_policy.h"
#include "learning/train_params.h"
#include "learning/trainer.h"
#include "ui/lab/greedy_speed.h"
#include "ui/lab/workers.h"

namespace crawlerlab::lab {

// Where the curves change regime: a new attempt after a failed one (docs/model.md, "Retries"),
// or the start of policy exploration.
struct CurveMark {
  int episode = 0;  // index into the curves of its first episode
  TrainPhase phase = TrainPhase::training;
  int attempt = 1;
};

// What the render thread sees of a training run.
struct TrainSnapshot {
  int version = 0;                  // bumps after every episode
  std::vector<double> g;            // G per episode, mean over the tables
  std::vector<double> epsilon, alpha;  // per episode
  std::vector<CurveMark> marks;     // attempts after the first, exploration
  std::vector<SpeedPoint> speed;    // greedy policy's vbar, episodes in order (some skipped)
  std::optional<GreedyPolicy> greedy;  // after the last episode
  TrainPhase phase = TrainPhase::training;
  int attempt = 1, episode = 0;     // within the phase
  int frozen_tables = 0, tables = 0;
  long long steps = 0;              // learning steps so far
  double steps_per_second = 0;
  bool finished = false;            // the protocol ran to its end (or failed)
  std::string error;                // why the worker stopped early, if it did
};

class TrainerThread {
 public:
  // Starts training with resolved, validated parameters `p`, in memory: on a worker thread, or
  // in WorkerMode::frame_slices at the first pump().
  explicit TrainerThread(const TrainParams& p, WorkerMode mode = platform_worker_mode());
  // Stops the worker at its next episode boundary.
  ~TrainerThread();
  TrainerThread(const TrainerThread&) = delete;
  TrainerThread& operator=(const TrainerThread&) = delete;

  // Holds the worker at the next episode boundary.
  void pause();
  // Lets a paused worker continue.
  void resume();
  bool paused() const { return paused_; }
  // Slows training to at most this many episodes per second (0: as fast as it goes), for demos.
  void set_episode_rate_limit(double per_second) { rate_limit_ = per_second; }

  // Without a thread: trains for about `seconds` (whole chunks of an episode, so a little more),
  // then measures one batch of the speed curve. Does nothing with a thread.
  void pump(double seconds);
  WorkerMode mode() const { return mode_; }

  // Version of the latest snapshot (cheap; no lock).
  int version() const { return version_; }
  // Copies the latest snapshot.
  TrainSnapshot snapshot() const;
  // Blocks (or, without a thread, pumps) until `episodes` episodes are done (or the run
  // finished), at most `timeout_s`; for tests.
  bool wait_for_episodes(int episodes, double timeout_s);
  // Blocks (or pumps) until the speed curve has `points` points, at most `timeout_s`; for tests.
  bool wait_for_speed_points(int points, double timeout_s);

  const TrainParams& params() const { return params_; }

 private:
  void work();
  // Adds the evaluator's points to the snapshot.
  void add_speed(std::vector<SpeedPoint> points);
  // Adds the episode to the snapshot and hands its greedy policy to the speed curve.
  void publish(const Trainer& trainer, const EpisodeReport& report);
  // Publishes the episode, then waits out the pacing and any pause; false when told to stop.
  bool on_episode(const Trainer& trainer, const EpisodeReport& report);
  // Marks the run finished, with `error` if it failed.
  void finish(const std::string& error);
  // Pumps until `done` holds or `timeout_s` passes (frame_slices); true if it held.
  bool pump_until(const std::function<bool()>& done, double timeout_s);

  TrainParams params_;
  WorkerMode mode_;
  mutable std::mutex mu_;
  mutable std::condition_variable cv_;
  TrainSnapshot snap_;
  std::atomic<int> version_{0};
  std::atomic<bool> paused_{false}, stop_{false};
  std::atomic<double> rate_limit_{0};
  double last_episode_time_ = 0;
  double start_time_ = 0;
  std::unique_ptr<Trainer> sliced_;  // frame_slices: the run, between pumps
  std::unique_ptr<GreedySpeedEvaluator> speed_;  // outlives the worker, which feeds it
  std::thread worker_;
};

}  // namespace crawlerlab::lab
