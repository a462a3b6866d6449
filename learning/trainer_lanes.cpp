#include "learning/trainer_lanes.h"

#include <algorithm>
#include <stdexcept>

#include "io/clock.h"

namespace crawlerlab {

namespace {

// What every member of one set of lanes shares: the lanes step one crawler model, and its
// agents learn with one architecture and one set of centres.
bool same_model(const TrainParams& a, const TrainParams& b) {
  return a.crawler == b.crawler && a.arch == b.arch && a.centers == b.centers;
}

// What keeps runs in training on one clock, compared field by field: their members must play
// episodes of the same lengths and retry at the same episodes.
bool same_clock(const TrainParams& a, const TrainParams& b) {
  return same_model(a, b) && a.steps_per_episode == b.steps_per_episode && a.retry_extra_steps == b.retry_extra_steps &&
         a.max_episodes == b.max_episodes && a.max_attempts == b.max_attempts;
}

// The same for exploration, whose crawler restarts and whose episodes have their own length:
// runs that trained for different attempts and episodes explore on one clock.
bool same_exploration_clock(const TrainParams& a, const TrainParams& b) {
  return same_model(a, b) && a.exploration_steps == b.exploration_steps && a.exploration_episodes == b.exploration_episodes;
}

}  // namespace

bool TrainerLanes::can_enter(const Trainer& t) {
  return (t.phase_ == TrainPhase::training || t.phase_ == TrainPhase::exploration) &&
         t.crawler_.step_count() % Cpg::kResync == 0;
}

bool TrainerLanes::can_share(const Trainer& a, const Trainer& b) {
  if (!can_enter(a) || !can_enter(b) || a.phase_ != b.phase_ || a.episode_ != b.episode_ ||
      a.episode_done_ != b.episode_done_ || a.crawler_.step_count() != b.crawler_.step_count() ||
      a.crawler_.time() != b.crawler_.time())
    return false;
  if (a.phase_ == TrainPhase::exploration) return same_exploration_clock(a.p_, b.p_);
  return same_clock(a.p_, b.p_) && a.attempt_ == b.attempt_ && a.steps_per_episode_ == b.steps_per_episode_;
}

bool TrainerLanes::waits_to_explore(const Trainer& t) {
  return can_enter(t) && t.phase_ == TrainPhase::exploration && t.episode_ == 0 && t.episode_done_ == 0;
}

bool TrainerLanes::may_explore_with(const Trainer& waiting, const Trainer& other) {
  return other.phase_ == TrainPhase::training && same_exploration_clock(waiting.p_, other.p_);
}

TrainerLanes::TrainerLanes(std::vector<Trainer*> members) : members_(std::move(members)) {
  if (members_.empty() || members_.size() > static_cast<size_t>(CrawlerLanes::kLanes))
    throw std::invalid_argument("TrainerLanes: 1 to 8 trainers");
  const Trainer& first = *members_.front();
  for (const Trainer* t : members_)
    if (!can_share(first, *t)) throw std::invalid_argument("TrainerLanes: trainers that cannot share lanes");
  phase_ = first.phase_;
  lanes_ = std::make_unique<CrawlerLanes>(first.p_.crawler);
  lanes_->restore_clock(first.crawler_.time(), first.crawler_.step_count());
  for (size_t l = 0; l < members_.size(); ++l) {
    const Crawler& c = members_[l]->crawler_;
    lanes_->restore_lane(static_cast<int>(l), c.positions(), c.velocities(), c.spring_bits());
  }
}

void TrainerLanes::write_back() {
  std::vector<double> x, v;
  std::vector<std::uint8_t> bits;
  for (size_t l = 0; l < members_.size(); ++l) {
    lanes_->lane_state(static_cast<int>(l), x, v, bits);
    members_[l]->crawler_.restore(x, v, bits, lanes_->time(), lanes_->step_count());
  }
}

void TrainerLanes::sync() {
  if (!checkpointable()) throw std::logic_error("TrainerLanes: not on a re-synchronisation of the CPG");
  write_back();
}

void TrainerLanes::release() {
  sync();
  members_.clear();
}

std::vector<EpisodeReport> TrainerLanes::advance(const std::function<bool()>& pause) {
  // The chunks of Trainer::play_episode: they end where the CPG re-synchronises.
  constexpr long long kChunk = 256LL * Cpg::kResync;
  const size_t n = members_.size();
  std::vector<EpisodeReport> reports(n);
  if (n == 0) return reports;
  long long total = 0;
  for (Trainer* t : members_) total = t->begin_episode();  // the same length for every member
  std::vector<QLearner*> learners;
  std::vector<Rng> rngs;
  for (Trainer* t : members_) learners.push_back(t->learner_.get()), rngs.push_back(t->rng_);
  long long done = members_.front()->episode_done_;
  while (done < total) {
    long long steps = total - done;
    if (pause) {
      const long long at = lanes_->step_count();
      steps = std::min(steps, (at + kChunk) / Cpg::kResync * Cpg::kResync - at);
    }
    const double t0 = now_seconds();
    try {
      QLearner::train_lanes(learners, *lanes_, rngs, steps);
    } catch (...) {
      for (size_t l = 0; l < n; ++l) members_[l]->rng_ = rngs[l];
      throw;
    }
    // The lanes' wall time, shared equally: each run's steps per second is its share of them.
    const double seconds = (now_seconds() - t0) / static_cast<double>(n);
    done += steps;
    for (size_t l = 0; l < n; ++l) {
      members_[l]->rng_ = rngs[l];
      members_[l]->account(steps, seconds);
      members_[l]->episode_done_ = done;
    }
    if (pause && done < total && pause()) {
      write_back();
      for (size_t l = 0; l < n; ++l) reports[l] = members_[l]->paused_report();
      return reports;
    }
  }
  for (size_t l = 0; l < n; ++l) {
    members_[l]->episode_done_ = 0;
    reports[l] = members_[l]->end_episode();
  }
  // Those whose phase ended leave; the others move down to fill lanes 0 .. n' - 1.
  std::vector<Trainer*> staying;
  for (size_t l = 0; l < n; ++l) {
    if (members_[l]->phase_ != phase_) continue;
    if (staying.size() != l) lanes_->copy_lane(static_cast<int>(l), static_cast<int>(staying.size()));
    staying.push_back(members_[l]);
  }
  members_ = std::move(staying);
  return reports;
}

}  // namespace crawlerlab
