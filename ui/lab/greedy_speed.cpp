#include "ui/lab/greedy_speed.h"

#include <algorithm>
#include <cmath>
#include <limits>
#ifdef __linux__
#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>
#endif

#include "engine/crawler_lanes.h"
#include "io/clock.h"
#include "learning/lane_evaluation.h"

namespace crawlerlab::lab {

namespace {
// Distinct policies remembered: a run's greedy policy mostly flips between a few.
constexpr std::size_t kCacheSize = 64;
}  // namespace

GreedySpeedEvaluator::GreedySpeedEvaluator(const CrawlerParams& p, Publish publish, WorkerMode mode)
    : params_(p), publish_(std::move(publish)), mode_(mode) {
  if (mode_ == WorkerMode::threads) worker_ = std::thread([this] { work(); });
}

GreedySpeedEvaluator::~GreedySpeedEvaluator() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void GreedySpeedEvaluator::submit(int episode, GreedyPolicy policy) {
  {
    std::lock_guard lock(mu_);
    pending_.emplace_back(episode, std::move(policy));
    while (pending_.size() > static_cast<std::size_t>(kMaxPending)) pending_.pop_front();
  }
  cv_.notify_all();
}

bool GreedySpeedEvaluator::pump() {
  if (mode_ == WorkerMode::threads || now_seconds() - last_pump_ < kPumpInterval) return false;
  std::deque<std::pair<int, GreedyPolicy>> batch;
  {
    std::lock_guard lock(mu_);
    batch.swap(pending_);
  }
  if (batch.empty()) return false;
  measure(batch);
  last_pump_ = now_seconds();
  return true;
}

const double* GreedySpeedEvaluator::cached(const GreedyPolicy& p) const {
  for (const auto& [policy, v] : cache_)
    if (policy == p) return &v;
  return nullptr;
}

void GreedySpeedEvaluator::work() {
#ifdef __linux__
  // As low a priority as the trainer's (trainer_thread.cpp): the window keeps its frame rate.
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
#endif
  for (;;) {
    std::deque<std::pair<int, GreedyPolicy>> batch;
    {
      std::unique_lock lock(mu_);
      cv_.wait(lock, [&] { return stop_ || !pending_.empty(); });
      if (stop_) return;
      batch.swap(pending_);
    }
    measure(batch);
  }
}

void GreedySpeedEvaluator::measure(const std::deque<std::pair<int, GreedyPolicy>>& batch) {
  constexpr int L = CrawlerLanes::kLanes;
  std::vector<SpeedPoint> points;
  // New policies to play, newest first, at most one lane group: older ones are skipped.
  std::vector<std::pair<int, const GreedyPolicy*>> fresh;
  for (auto it = batch.rbegin(); it != batch.rend(); ++it) {
    if (const double* v = cached(it->second)) {
      points.push_back({it->first, *v});
      continue;
    }
    bool duplicate = false;
    for (auto& [e, p] : fresh) duplicate = duplicate || *p == it->second;
    if (!duplicate && static_cast<int>(fresh.size()) < L) fresh.emplace_back(it->first, &it->second);
  }
  if (!fresh.empty()) {
    std::vector<const GreedyPolicy*> ptrs;
    for (auto& [e, p] : fresh) ptrs.push_back(p);
    std::vector<double> v(ptrs.size(), std::numeric_limits<double>::quiet_NaN());
    try {
      v = evaluate_greedy_lanes(params_, ptrs, kSteps);
    } catch (const std::exception&) {
      // An unstable crawler (damped, large mass): the point shows as a gap, not as a speed.
    }
    for (std::size_t k = 0; k < ptrs.size(); ++k) {
      cache_.emplace_back(*ptrs[k], v[k]);
      if (cache_.size() > kCacheSize) cache_.pop_front();
    }
    // Episodes of the batch equal to a freshly played policy share its speed.
    for (const auto& item : batch) {
      // Not a structured binding: clang before 16 cannot capture one in the lambda.
      const int e = item.first;
      const GreedyPolicy& p = item.second;
      if (std::any_of(points.begin(), points.end(), [&](const SpeedPoint& q) { return q.episode == e; })) continue;
      if (const double* c = cached(p)) points.push_back({e, *c});
    }
  }
  std::sort(points.begin(), points.end(), [](const SpeedPoint& a, const SpeedPoint& b) { return a.episode < b.episode; });
  if (!points.empty()) publish_(std::move(points));
}

}  // namespace crawlerlab::lab
