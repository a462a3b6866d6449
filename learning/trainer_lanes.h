// The training phase of several runs of one point (the same parameters but the seed) played
// together in the lanes of one CrawlerLanes (QLearner::train_lanes), each lane bit for bit the
// run it would be alone: the same curve, tables, generator and crawler states, so that a run's
// results and checkpoints do not depend on the runs it shared lanes with.
//
// The runs of one point play episodes of the same lengths on the same clock: they start
// together, retry together (every attempt has the same number of episodes) and end training
// at different episodes. A run leaves the lanes when its phase ends. Exploration restarts the
// crawler, so runs that ended training at different episodes, even attempts, explore on one
// clock again: in lanes of their own, once they have all reached it. While in the lanes a run's state is
// in the lanes, not in its Trainer's crawler: a pause writes it back there, on a
// re-synchronisation of the CPG, so that save() can be taken.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "engine/crawler_lanes.h"
#include "learning/trainer.h"

namespace crawlerlab {

class TrainerLanes {
 public:
  // Whether `t` can train in lanes: a run in its training or exploration phase, on a
  // re-synchronisation of the CPG (where its crawler can be loaded into a lane).
  static bool can_enter(const Trainer& t);
  // Whether `a` and `b` can share lanes now: both can enter, they are in the same phase, they
  // have the same crawler, the same architecture and the same episodes (and in training the
  // same attempts: what keeps them on one clock; the runs of one point, which differ in the
  // seed alone, do), and they are at the same step of the same episode.
  static bool can_share(const Trainer& a, const Trainer& b);
  // Whether `t` stands at the start of its exploration, where runs that ended training apart
  // meet on one clock.
  static bool waits_to_explore(const Trainer& t);
  // Whether `other`, still training, may reach the start of exploration on `waiting`'s clock.
  static bool may_explore_with(const Trainer& waiting, const Trainer& other);

  // The fewest runs of architecture `s` for which lanes are faster than playing them one after
  // another (docs/performance.md, "Eight learners in lanes"): eight lanes of one-sucker agents
  // step in the time of about 3.8 hive, 5.5 distributed, 2.7 cc or 1.3 cc-hive steps alone
  // (one sucker per centre). Keyed tables learn lane by lane and share only the physics.
  static int members_worth_lanes(const ArchSpec& s) {
    if (!one_sucker_agents(s)) return kKeyedMembersWorthLanes;
    switch (s.kind) {
      case ArchKind::hive: return 4;
      case ArchKind::cc: return 3;
      case ArchKind::cc_hive: return 2;
      default: return 6;
    }
  }
  // Eight lanes of keyed tables (central, centres of several suckers) take about three quarters
  // of their runs' time alone; four gained nothing measurable.
  static constexpr int kKeyedMembersWorthLanes = 6;

  // Loads up to CrawlerLanes::kLanes trainers, each of which can share lanes with the first,
  // into lanes; throws std::invalid_argument otherwise. They must outlive this object.
  explicit TrainerLanes(std::vector<Trainer*> members);

  // Plays every member's next training episode, or the rest of a paused one, as advance()
  // would one member after another, and returns their reports in the order of members() as it
  // was. With `pause`, the episode is played in chunks as advance() plays it, and once pause()
  // says so between two chunks, every member's state is written back to it and the reports
  // are paused: save() can be taken. The members whose phase ended leave the lanes.
  std::vector<EpisodeReport> advance(const std::function<bool()>& pause = {});
  // Writes every member's state back to it, so that save() can be taken, and plays on. Only on
  // a re-synchronisation of the CPG; throws std::logic_error elsewhere.
  void sync();
  // sync(), and empties the lanes, so that each goes on alone
  // (advance() plays the rest of its episode). Only on a re-synchronisation of the CPG, where
  // a paused advance() stops (or an episode that ends there); throws std::logic_error elsewhere.
  void release();
  // Whether the lanes stand on a re-synchronisation of the CPG (release() and save() can be taken).
  bool checkpointable() const { return lanes_->step_count() % Cpg::kResync == 0; }
  // The trainers in the lanes, lane 0 first.
  const std::vector<Trainer*>& members() const { return members_; }
  bool empty() const { return members_.empty(); }

 private:
  // Writes lane l's crawler into members_[l]'s crawler (on a re-synchronisation of the CPG).
  void write_back();

  std::vector<Trainer*> members_;
  // The phase the members play: a member leaves when it ends.
  TrainPhase phase_ = TrainPhase::training;
  std::unique_ptr<CrawlerLanes> lanes_;
};

}  // namespace crawlerlab
