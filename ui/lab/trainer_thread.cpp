#include "ui/lab/trainer_thread.h"

#include <chrono>
#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "io/clock.h"

namespace crawlerlab::lab {

namespace fs = std::filesystem;

TrainerThread::TrainerThread(const TrainParams& p, WorkerMode mode) : params_(p), mode_(mode) {
  speed_ = std::make_unique<GreedySpeedEvaluator>(
      p.crawler, [this](std::vector<SpeedPoint> points) { add_speed(std::move(points)); }, mode);
  if (mode_ == WorkerMode::threads) worker_ = std::thread([this] { work(); });
}

TrainerThread::~TrainerThread() {
  stop_ = true;
  {
    std::lock_guard lock(mu_);
    paused_ = false;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
  speed_.reset();  // before the mutex its callback takes goes
}

void TrainerThread::pause() { paused_ = true; }

void TrainerThread::resume() {
  {
    std::lock_guard lock(mu_);
    paused_ = false;
  }
  cv_.notify_all();
}

TrainSnapshot TrainerThread::snapshot() const {
  std::lock_guard lock(mu_);
  return snap_;
}

bool TrainerThread::pump_until(const std::function<bool()>& done, double timeout_s) {
  const double end = now_seconds() + timeout_s;
  for (;;) {
    {
      std::lock_guard lock(mu_);
      if (done()) return true;
    }
    if (now_seconds() > end) return false;
    pump(0.01);
  }
}

bool TrainerThread::wait_for_episodes(int episodes, double timeout_s) {
  if (mode_ == WorkerMode::frame_slices)
    return pump_until(
        [&] { return snap_.finished || static_cast<int>(snap_.g.size()) >= episodes; }, timeout_s);
  std::unique_lock lock(mu_);
  return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                      [&] { return snap_.finished || static_cast<int>(snap_.g.size()) >= episodes; });
}

bool TrainerThread::wait_for_speed_points(int points, double timeout_s) {
  if (mode_ == WorkerMode::frame_slices)
    return pump_until(
        [&] { return static_cast<int>(snap_.speed.size()) >= points; }, timeout_s);
  std::unique_lock lock(mu_);
  return cv_.wait_for(lock, std::chrono::duration<double>(timeout_s),
                      [&] { return static_cast<int>(snap_.speed.size()) >= points; });
}

void TrainerThread::add_speed(std::vector<SpeedPoint> points) {
  {
    std::lock_guard lock(mu_);
    // Batches come in order, but a cached point may repeat an episode already shown.
    for (const SpeedPoint& p : points)
      if (snap_.speed.empty() || p.episode > snap_.speed.back().episode) snap_.speed.push_back(p);
    snap_.version = ++version_;
  }
  cv_.notify_all();
}

void TrainerThread::publish(const Trainer& trainer, const EpisodeReport& report) {
  const double t = now_seconds();
  const double steps_per_second =
      t > start_time_ ? static_cast<double>(trainer.learning_steps()) / (t - start_time_) : 0.0;
  const CurveRow& row = *report.row;
  double g = 0;
  for (double v : row.g) g += v;
  g /= row.g.empty() ? 1.0 : static_cast<double>(row.g.size());
  GreedyPolicy greedy = greedy_policy(trainer.learner());
  {
    std::lock_guard lock(mu_);
    const bool new_attempt = snap_.g.empty() ? row.attempt > 1 : row.attempt != snap_.attempt;
    const bool exploring = row.phase == TrainPhase::exploration && (snap_.g.empty() || snap_.phase != row.phase);
    if (new_attempt || exploring) snap_.marks.push_back({static_cast<int>(snap_.g.size()), row.phase, row.attempt});
    snap_.g.push_back(g);
    snap_.epsilon.push_back(row.epsilon);
    snap_.alpha.push_back(row.alpha);
    speed_->submit(static_cast<int>(snap_.g.size()) - 1, greedy);  // its lock is never held while taking ours
    snap_.greedy = std::move(greedy);
    snap_.phase = row.phase;
    snap_.attempt = row.attempt;
    snap_.episode = row.episode;
    snap_.frozen_tables = report.frozen_tables;
    snap_.tables = report.tables;
    snap_.steps = trainer.learning_steps();
    snap_.steps_per_second = steps_per_second;
    snap_.version = ++version_;
  }
  cv_.notify_all();
}

bool TrainerThread::on_episode(const Trainer& trainer, const EpisodeReport& report) {
  publish(trainer, report);
  // Demo pacing, then the pause point; both wake up at once when the lab stops the run.
  const double limit = rate_limit_;
  if (limit > 0) {
    const double wait = last_episode_time_ + 1.0 / limit - now_seconds();
    if (wait > 0) {
      std::unique_lock lock(mu_);
      cv_.wait_for(lock, std::chrono::duration<double>(wait), [&] { return stop_.load(); });
    }
  }
  last_episode_time_ = now_seconds();
  std::unique_lock lock(mu_);
  cv_.wait(lock, [&] { return !paused_ || stop_; });
  return !stop_;
}

void TrainerThread::work() {
#ifdef __linux__
  // A lower priority for this thread only (Linux schedules threads as tasks): on a busy machine
  // the render thread wins the cores, so the window keeps its frame rate and training slows.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
  try {
    // The lab drives the trainer in memory, one episode at a time: no folder, nothing to clean.
    Trainer trainer(params_);
    start_time_ = last_episode_time_ = now_seconds();
    while (!trainer.done() && !stop_)
      if (!on_episode(trainer, trainer.advance())) break;
  } catch (const std::exception& e) {
    finish(e.what());
    return;
  }
  finish("");
}

void TrainerThread::finish(const std::string& error) {
  {
    std::lock_guard lock(mu_);
    if (!error.empty()) snap_.error = error;
    snap_.finished = true;
    snap_.version = ++version_;
  }
  cv_.notify_all();
}

void TrainerThread::pump(double seconds) {
  if (mode_ == WorkerMode::threads) return;
  const double deadline = now_seconds() + seconds;
  bool finished = false;
  {
    std::lock_guard lock(mu_);
    finished = snap_.finished;
  }
  if (!finished && !paused_) {
    try {
      if (!sliced_) {
        sliced_ = std::make_unique<Trainer>(params_);
        start_time_ = now_seconds();
        last_episode_time_ = start_time_ - 1e9;  // the first episode starts at once, as on a thread
      }
      // Whole episodes while the slice lasts, the last one in chunks that stop at the deadline
      // (and go on at the next pump); at most one episode per pump under a demo's rate limit.
      const double limit = rate_limit_;
      while (!sliced_->done() && !paused_) {
        if (limit > 0 && now_seconds() < last_episode_time_ + 1.0 / limit) break;
        const EpisodeReport report = sliced_->advance([&] { return now_seconds() > deadline; });
        if (report.paused) break;
        publish(*sliced_, report);
        last_episode_time_ = now_seconds();
        if (limit > 0 || now_seconds() > deadline) break;
      }
      if (sliced_->done()) finish("");
    } catch (const std::exception& e) {
      finish(e.what());
    }
  }
  speed_->pump();
}

}  // namespace crawlerlab::lab
