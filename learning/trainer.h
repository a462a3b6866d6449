// The training protocol of MODEL.md section 6: scheduled episodes on one continuous trajectory,
// the plateau test (per agent for distributed, which freezes converged agents), retries with
// longer episodes, policy exploration storing one greedy policy per episode, and evaluation of
// the unique policies. Checkpoints at episode boundaries make a run resumable bit for bit.
//
// Files it writes into its folder (CSV/NPY; the CLI adds config.toml, JSON policy, summary):
//   learning_curve.csv  phase, attempt, episode, steps, epsilon, alpha, G_0 .. G_{T-1}
//   policies.csv        id, multiplicity, velocity, first_episode (exploration episode, 0 = end of training)
//   policies.npy        int32 (unique policies x all table rows): greedy action of each row
//   q_table_<t>.npy     final Q of table t (states x actions)
//   checkpoint.bin      the whole state at the last checkpoint; removed when the run completes
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/random.h"
#include "learning/architecture.h"
#include "learning/plateau.h"
#include "learning/policy_set.h"
#include "learning/q_learner.h"
#include "learning/schedule.h"
#include "learning/train_params.h"

namespace crawlerlab {

enum class TrainPhase : int { training = 0, exploration = 1, done = 2 };

// One row of learning_curve.csv.
struct CurveRow {
  TrainPhase phase = TrainPhase::training;
  int attempt = 1, episode = 0;
  long long steps = 0;
  double epsilon = 0, alpha = 0;
  std::vector<double> g;  // one per table
};

// What the progress callback sees after each episode.
struct EpisodeInfo {
  const CurveRow* row = nullptr;
  int frozen_tables = 0, tables = 0;
  double steps_per_second = 0;   // training steps per wall second in this session
  double eta_seconds = 0;        // to the end of the run if it converges at the earliest
};

struct TrainHooks {
  std::function<void(const EpisodeInfo&)> on_episode;  // after every episode
  std::function<bool()> should_stop;                   // polled at episode boundaries
};

enum class TrainStatus { done, interrupted };

class Trainer {
 public:
  // A new run of the resolved, validated parameters `p`, writing into `dir` (which must exist).
  Trainer(const TrainParams& p, std::filesystem::path dir);
  ~Trainer();
  // Continues the run whose checkpoint is in `dir`; `p` must be the run's parameters. Throws
  // FileError when the checkpoint is missing or does not match `p`.
  static std::unique_ptr<Trainer> resume(const TrainParams& p, std::filesystem::path dir);

  // Runs until the end or until hooks.should_stop() returns true at a checkpointable episode
  // boundary (then the folder holds a checkpoint and run() returns interrupted).
  TrainStatus run(const TrainHooks& hooks = {});

  const TrainParams& params() const { return p_; }
  TrainPhase phase() const { return phase_; }
  // Episode at which training reached its plateau; -1 when no attempt converged.
  int converged_episode() const { return converged_episode_; }
  int attempts() const { return attempt_; }
  const std::vector<CurveRow>& curve() const { return curve_; }
  const PolicySet& policies() const { return policies_; }
  const QLearner& learner() const { return *learner_; }
  // Training and exploration steps so far, and the wall seconds they took (all sessions).
  long long learning_steps() const { return learning_steps_; }
  double learning_seconds() const { return learning_seconds_; }

 private:
  Trainer(const TrainParams& p, std::filesystem::path dir, bool fresh);
  void start_attempt();
  void start_exploration();
  bool checkpointable() const;
  void write_checkpoint() const;
  void read_checkpoint();
  void write_curve() const;
  void write_results() const;
  CurveRow episode_row(double epsilon, double alpha, long long steps) const;

  TrainParams p_;
  std::filesystem::path dir_;
  std::unique_ptr<Architecture> arch_;
  std::unique_ptr<QLearner> learner_;
  Crawler crawler_;
  Rng rng_;
  PlateauParams plateau_;
  LinearSchedule epsilon_, alpha_;

  TrainPhase phase_ = TrainPhase::training;
  int attempt_ = 1, episode_ = 0, converged_episode_ = -1;
  long long steps_per_episode_ = 0, learning_steps_ = 0;
  double learning_seconds_ = 0;
  std::vector<std::vector<double>> g_;  // per table, this attempt
  std::vector<CurveRow> curve_;
  PolicySet policies_;
};

}  // namespace crawlerlab
