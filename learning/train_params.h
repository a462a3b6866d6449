// Every parameter of the training protocol (docs/model.md, "Q-learning" and "Training
// protocol"), with the paper's values as defaults. Fields left at 0 (or negative, for rates) take the architecture's default in
// resolve(); the resolved values are what a run records. The number of suckers lives in one
// place, crawler.suckers; spec() derives the architecture from it.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "engine/fields.h"
#include "engine/params.h"
#include "learning/architecture.h"
#include "learning/plateau.h"
#include "learning/q_learner.h"
#include "learning/schedule.h"

namespace crawlerlab {

// The decreasing rates of the first episodes (docs/model.md, "Training protocol").
struct ScheduleParams {
  double epsilon_start = 0.9, epsilon_end = 0.001;
  double alpha_start = 0.1, alpha_end = 0.001;
  int episodes = 1000;  // episodes over which the rates decrease linearly

  LinearSchedule epsilon() const { return {epsilon_start, epsilon_end, episodes}; }
  LinearSchedule alpha() const { return {alpha_start, alpha_end, episodes}; }
};

struct TrainParams {
  ArchKind arch = ArchKind::hive;
  int centers = 0;  // control centres K: required for cc and cc-hive, 1 for central, 0 otherwise
  CrawlerParams crawler;
  std::uint64_t seed = 1;

  double gamma = 0.999;
  QInit init = QInit::shared;     // initial Q values: one draw per kind of agent (the authors')
  ScheduleParams schedule;
  int max_episodes = 1500;        // per attempt
  int max_attempts = 5;
  long long steps_per_episode = 0;  // 0: hive 6000, distributed 54000, cc-hive K=2 60000,
                                    // cc K=2 100000, central 1000000, other cc 20000
  long long retry_extra_steps = 0;  // 0: 6000 for sucker agents, 20000 for control centres
  bool retry_keeps_tables = false;  // a retry keeps the learned Q (a labelled variant; the paper
                                    // and the authors' code draw new tables)
  PlateauParams plateau{1000, 100, 0, -1};  // threshold 0: 0.01, central 0.005; decimals < 0:
                                            // the threshold's (2 for 0.01, 3 for 0.005)

  int exploration_episodes = 500;
  long long exploration_steps = 0;  // 0: 6000 for sucker agents, 20000 for control centres
  double exploration_alpha = -1;    // < 0: hive 0.001, distributed 0.005, cc-hive 0.005,
  double exploration_epsilon = -1;  //      cc 0.01, central 0.2; epsilon 0.01, 0.006, 0.02, 0.01, 0.1

  long long eval_steps = 20000;   // greedy steps after crawler.equilibration_steps idle ones
  int best_count = 250;           // policies in the weighted best-half statistics

  double max_table_gb = 8.0;      // refuse tables larger than this (GB = 1e9 bytes)
  double checkpoint_seconds = 60; // also checkpoint at the first episode boundary after this

  // The architecture these parameters train: arch and centers on crawler.suckers suckers.
  ArchSpec spec() const { return {arch, crawler.suckers, centers}; }
};

// The fields of TrainParams ([training] in config.toml, one option each), `arch` and `init` as
// choices read and written by name.
std::span<const Field<TrainParams>> train_fields();

// The decimals a plateau threshold is written with (0.01: 2, 0.005: 3), at most 15: the
// paper's code rounds the plateau distance to its tolerance's decimals.
int threshold_decimals(double threshold);

// Fills every architecture-dependent default (the sentinel values above).
TrainParams resolve(TrainParams p);
// An empty error when the resolved parameters are usable, else the offending field and why:
// the crawler's fields, the architecture's, the protocol's, and the table memory.
FieldError validate(const TrainParams& p);

}  // namespace crawlerlab
