// The training protocol of docs/model.md, "Training protocol", in memory: scheduled episodes on one continuous
// trajectory, the plateau test (per agent for distributed, which freezes converged agents),
// retries with longer episodes, policy exploration storing one greedy policy per episode, and
// evaluation of the unique policies. The caller advances it one episode at a time and decides
// what to do between episodes (report, checkpoint, stop, draw); store/run_folder.h runs it into
// a run folder, the lab drives it directly. save() and load() make a run resumable bit for bit,
// also in the middle of an episode (an episode of central is a million steps, 30 s and more).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "engine/crawler.h"
#include "engine/random.h"
#include "io/binary.h"
#include "learning/architecture.h"
#include "learning/plateau.h"
#include "learning/policy_set.h"
#include "learning/q_learner.h"
#include "learning/schedule.h"
#include "learning/train_params.h"

namespace crawlerlab {

enum class TrainPhase : int { training = 0, exploration = 1, done = 2 };

// One row of the learning curve: an episode's rates and G of every table at its end.
struct CurveRow {
  TrainPhase phase = TrainPhase::training;
  int attempt = 1, episode = 0;
  long long steps = 0;
  double epsilon = 0, alpha = 0;
  std::vector<double> g;  // one per table
};

// What one call of Trainer::advance() did.
struct EpisodeReport {
  const CurveRow* row = nullptr;  // the episode's row of the curve
  int frozen_tables = 0, tables = 0;  // as the episode ended
  bool finished = false;          // that was the last episode: the policies are evaluated
  bool paused = false;            // advance() stopped inside the episode (row is null): save() now
};

class Trainer {
 public:
  // A new run of the resolved, validated parameters `p`.
  explicit Trainer(const TrainParams& p);
  ~Trainer();

  // Plays the next episode (training or exploration), or the rest of a paused one; after the
  // last exploration episode it also evaluates the stored policies, and done() becomes true.
  // With `pause`, the episode is played in chunks that end where save() can be taken, and
  // advance() returns a paused report as soon as pause() says so between two chunks.
  EpisodeReport advance(const std::function<bool()>& pause = {});
  bool done() const { return phase_ == TrainPhase::done; }
  // True where save() can be taken: the engine's CPG re-synchronises its rotation from the
  // exact time every Cpg::kResync steps, and restoring elsewhere would not give the same bits.
  bool checkpointable() const;
  // Steps already played of the current episode (non-zero only after a paused advance()).
  long long episode_progress() const { return episode_done_; }
  // Learning steps left if the run converges at the earliest (for an ETA).
  double steps_left_at_best() const;

  // The format save() writes (a checkpoint's version), and the oldest load() reads: format 5
  // lacks the policy sequence (PolicySet::sequence()), read back as unknown.
  static constexpr int kStateFormat = 6, kOldestStateFormat = 5;
  // (whole state) => (scalars appended to `w` in `format`, the Q tables to write after them,
  // in order). An older format loses what it lacks (tests of reading it).
  std::vector<std::span<const double>> save(BinaryWriter& w, int format = kStateFormat) const;
  // (a reader positioned after what save() wrote first, in `format`) => the state; throws
  // FileError when it does not fit these parameters.
  void load(BinaryReader& r, int format = kStateFormat);

  const TrainParams& params() const { return p_; }
  TrainPhase phase() const { return phase_; }
  // Episode at which training reached its plateau; -1 when no attempt converged.
  int converged_episode() const { return converged_episode_; }
  int attempts() const { return attempt_; }
  const std::vector<CurveRow>& curve() const { return curve_; }
  const PolicySet& policies() const { return policies_; }
  // The greedy policy training ended with (stored first), once exploration has begun.
  const StoredPolicy* training_policy() const { return policies_.policies().empty() ? nullptr : &policies_.policies().front(); }
  // The speed of the greedy policy at the end of exploration episode e (1-based), once the
  // policies are evaluated; NaN where an older checkpoint did not record which policy it was.
  double exploration_velocity(int e) const;
  // The first exploration episode whose greedy policy plays below half the training policy's
  // speed (docs/model.md, "Training protocol"), once evaluated; -1 if none.
  int collapse_episode() const;
  const QLearner& learner() const { return *learner_; }
  // Training and exploration steps so far and the wall seconds they took (all sessions).
  long long learning_steps() const { return learning_steps_; }
  double learning_seconds() const { return learning_seconds_; }
  // The exploration phase's share of them (all sessions).
  long long exploration_steps() const { return exploration_steps_; }
  double exploration_seconds() const { return exploration_seconds_; }
  // Peak resident memory in bytes: the largest of this process's so far and of the sessions
  // before a resume (as stored in the checkpoint).
  long long peak_rss_bytes() const;
  // Wall seconds of the final evaluation of the unique policies.
  double eval_seconds() const { return eval_seconds_; }

 private:
  // TrainerLanes (learning/trainer_lanes.h) plays the episodes of several trainers in lanes:
  // the same begin, steps and end as advance(), on its own crawlers.
  friend class TrainerLanes;
  // Sets the rates of the episode about to be played (or resumed); returns its length in steps.
  long long begin_episode();
  // What ends the episode just played: its row of the curve, the plateau test, the next attempt
  // or phase, and after the last exploration episode the evaluation of the stored policies.
  EpisodeReport end_episode();
  // The report of an episode stopped inside by a pause (frozen tables counted while training).
  EpisodeReport paused_report() const;
  // Counts `steps` learning steps that took `seconds` of wall time.
  void account(long long steps, double seconds);
  // A new attempt: schedule from its start, every agent learning, new tables unless told not to.
  void start_attempt(bool new_tables = true);
  void start_exploration();
  void train_steps(long long steps);
  // Plays what is left of an episode of `total` steps; false when pause() stopped it early.
  bool play_episode(long long total, const std::function<bool()>& pause);
  // The checkpoint's fields, once: save() walks them with a writer (Self const), load() with a
  // reader, which checks each group of fields as it is read (trainer.cpp).
  template <class Self, class Archive>
  static void visit(Self& t, Archive& a);
  // What load() checks and restores, each after its fields are read; r names the file in errors.
  struct CurveSteps {
    long long steps = 0, exploring = 0;  // of the curve's rows and the episode in progress
  };
  void check_counters(const BinaryReader& r) const;
  void restore_crawler(const BinaryReader& r, const std::vector<double>& x, const std::vector<double>& v,
                       const std::vector<std::uint8_t>& bits, double time, long long steps);
  void restore_freezes(const BinaryReader& r, const std::vector<std::uint8_t>& frozen);
  void check_g_curve(const BinaryReader& r, const std::vector<double>& g) const;
  void check_curve_row(const BinaryReader& r, const CurveRow& row, size_t index, CurveSteps& sums) const;
  void check_rows(const BinaryReader& r, size_t k, const std::vector<std::uint32_t>& resident,
                  const std::vector<std::uint8_t>& live, std::vector<std::uint32_t>& live_rows) const;
  CurveRow episode_row(double epsilon, double alpha, long long steps) const;

  TrainParams p_;
  std::unique_ptr<Architecture> arch_;
  std::unique_ptr<QLearner> learner_;
  Crawler crawler_;
  Rng rng_;
  LinearSchedule epsilon_, alpha_;

  TrainPhase phase_ = TrainPhase::training;
  int attempt_ = 1, episode_ = 0, converged_episode_ = -1;
  long long steps_per_episode_ = 0, learning_steps_ = 0;
  long long episode_done_ = 0;  // steps played of the current episode
  double learning_seconds_ = 0, eval_seconds_ = 0;
  long long exploration_steps_ = 0;
  double exploration_seconds_ = 0;
  long long stored_peak_rss_ = 0;  // bytes, of the sessions before a resume
  std::vector<std::vector<double>> g_;  // per table, this attempt
  std::vector<CurveRow> curve_;
  PolicySet policies_;
};

}  // namespace crawlerlab
