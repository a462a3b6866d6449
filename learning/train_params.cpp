#include "learning/train_params.h"

#include <array>
#include <cmath>
#include <cstdio>

namespace crawlerlab {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
// Bounds on step and episode counts: far above the paper's (10^6 steps an episode, a few
// thousand episodes), low enough that no counter they feed overflows and that a typo is
// refused rather than trained for years.
constexpr double kMaxSteps = 1e9, kMaxEpisodes = 1e6;
using F = Field<TrainParams>;
#define REF(member) [](TrainParams& p) -> FieldRef { return &p.member; }
const std::array<F, 26> kTrainFields = {{
    {"centers", REF(centers), "Control centres K (cc, cc-hive; must divide Ns)", 0, 4096, "must be in 1..suckers"},
    {"seed", REF(seed), "The run's one random seed (default 1)", 0, 18446744073709551615.0, "must be an integer >= 0"},
    {"gamma", REF(gamma), "Discount factor", 0, 1, "must be in [0, 1)", "", false, true},
    {"init", [](TrainParams& p) -> FieldRef { return choice_ref(&p.init, q_init_names()); },
     "Initial Q: shared (one draw per kind of agent, copied: the authors' code) or independent", 0, 0,
     "must be shared or independent"},
    {"epsilon_start", REF(schedule.epsilon_start), "Exploration rate at episode 1", 0, 1, "must be in [0, 1]"},
    {"epsilon_end", REF(schedule.epsilon_end), "Exploration rate from schedule_episodes on", 0, 1, "must be in [0, 1]"},
    {"alpha_start", REF(schedule.alpha_start), "Learning rate at episode 1", 0, 1, "must be in [0, 1]"},
    {"alpha_end", REF(schedule.alpha_end), "Learning rate from schedule_episodes on", 0, 1, "must be in [0, 1]"},
    {"schedule_episodes", REF(schedule.episodes), "Episodes over which the rates decrease linearly", 1, kMaxEpisodes,
     "must be in 1..1000000"},
    {"max_episodes", REF(max_episodes), "Episodes per attempt", 1, kMaxEpisodes, "must be in 1..1000000"},
    {"max_attempts", REF(max_attempts), "Attempts (retries with longer episodes) before giving up", 1, 1000,
     "must be in 1..1000"},
    {"steps_per_episode", REF(steps_per_episode), "Steps per training episode (0: the architecture's default)", 1,
     kMaxSteps, "must be in 1..1000000000"},
    {"retry_extra_steps", REF(retry_extra_steps), "Steps added to each episode on a retry (0: default)", 0, kMaxSteps,
     "must be in 0..1000000000"},
    {"retry_keeps_tables", REF(retry_keeps_tables),
     "A retry keeps the learned Q values and restarts the schedule (a variant; the paper draws new tables)", 0, 0, "",
     "--retry-keeps-tables"},
    {"plateau_start", REF(plateau.start), "First episode of the plateau test", 1, kMaxEpisodes, "must be in 1..1000000"},
    {"plateau_window", REF(plateau.window), "Episodes per mean of the plateau test", 1, kMaxEpisodes, "must be in 1..1000000"},
    {"plateau_threshold", REF(plateau.threshold), "Plateau when the rounded distance is <= this (0: default)", 0,
     kInf, "must be > 0", "", true, true},
    {"plateau_decimals", REF(plateau.decimals),
     "Decimals the plateau distance is rounded to (< 0: the threshold's, 2 for 0.01, 3 for 0.005)", 0, 15,
     "must be in 0..15"},
    {"exploration_episodes", REF(exploration_episodes), "Episodes of the policy-exploration phase", 0, kMaxEpisodes,
     "must be in 0..1000000"},
    {"exploration_steps", REF(exploration_steps), "Steps per exploration episode (0: default)", 1, kMaxSteps,
     "must be in 1..1000000000"},
    {"exploration_alpha", REF(exploration_alpha), "Learning rate while exploring (< 0: default)", 0, 1,
     "must be in [0, 1]"},
    {"exploration_epsilon", REF(exploration_epsilon), "Exploration rate while exploring (< 0: default)", 0, 1,
     "must be in [0, 1]"},
    {"eval_steps", REF(eval_steps), "Greedy steps of each policy's evaluation", 1, kMaxSteps, "must be in 1..1000000000"},
    {"best_count", REF(best_count), "Policies in the best-half statistics (at most exploration_episodes + 1: the policies a run stores)", 1,
     kMaxEpisodes + 1, "must be in 1..1000001"},
    {"max_table_gb", REF(max_table_gb), "Largest memory the Q tables may hold, in GB (checked as keyed tables write visited rows)", 0, kInf, "must be > 0", "", true},
    {"checkpoint_seconds", REF(checkpoint_seconds), "Seconds between checkpoints", 0, kInf, "must be a finite number >= 0", "", false,
     true},
}};
#undef REF
}  // namespace

std::span<const Field<TrainParams>> train_fields() { return kTrainFields; }

int threshold_decimals(double threshold) {
  // The fewest decimals that write the threshold, compared in units of the last one so that
  // 0.005's binary rounding does not matter.
  for (int d = 0; d < 15; ++d) {
    const double scaled = threshold * std::pow(10.0, d);
    const double whole = std::round(scaled);
    if (whole >= 1 && std::abs(scaled - whole) < 1e-6 * whole) return d;
  }
  return 15;
}

TrainParams resolve(TrainParams p) {
  const ArchKind k = p.arch;
  if (k == ArchKind::central) p.centers = 1;
  if (!has_centers(k)) p.centers = 0;
  const bool centres = has_centers(k);
  if (p.steps_per_episode == 0) {
    switch (k) {
      case ArchKind::hive: p.steps_per_episode = 6000; break;
      case ArchKind::distributed: p.steps_per_episode = 54000; break;
      case ArchKind::central: p.steps_per_episode = 1000000; break;
      case ArchKind::cc_hive: p.steps_per_episode = p.centers == 2 ? 60000 : 20000; break;
      case ArchKind::cc: p.steps_per_episode = p.centers == 2 ? 100000 : 20000; break;
    }
  }
  if (p.retry_extra_steps == 0) p.retry_extra_steps = centres ? 20000 : 6000;
  if (p.exploration_steps == 0) p.exploration_steps = centres ? 20000 : 6000;
  if (p.plateau.threshold == 0) p.plateau.threshold = k == ArchKind::central ? 0.005 : 0.01;
  if (p.plateau.decimals < 0) p.plateau.decimals = threshold_decimals(p.plateau.threshold);
  struct Rates { double alpha, epsilon; };
  const Rates r = k == ArchKind::hive ? Rates{0.001, 0.01}
                : k == ArchKind::distributed ? Rates{0.005, 0.006}
                : k == ArchKind::cc_hive ? Rates{0.005, 0.02}
                : k == ArchKind::cc ? Rates{0.01, 0.01}
                : Rates{0.2, 0.1};
  if (p.exploration_alpha < 0) p.exploration_alpha = r.alpha;
  if (p.exploration_epsilon < 0) p.exploration_epsilon = r.epsilon;
  return p;
}

FieldError validate(const TrainParams& p) {
  if (auto err = validate(p.crawler); !err.empty()) return err;
  if (p.crawler.periodic) return {"periodic", "periodic: training supports the open crawler only"};
  if ((p.arch == ArchKind::cc || p.arch == ArchKind::cc_hive) && p.centers == 0)
    return {"centers", "centers: required for " + std::string(arch_name(p.arch)) + " (K control centres, dividing suckers)"};
  if (auto err = validate(p.spec()); !err.empty()) return err;
  if (auto err = check_fields(p, train_fields()); !err.empty()) return err;
  // The least the tables hold; what a keyed table's visited rows add is checked as they are
  // written (QLearner::set_memory_limit).
  const double bytes = table_memory_floor_bytes(p.spec());
  if (bytes > p.max_table_gb * 1e9) {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "max_table_gb is %g GB, but the Q tables of %s on %d suckers need at least %.3g GB (%.0f bytes): refused",
                  p.max_table_gb, std::string(arch_name(p.arch)).c_str(), p.crawler.suckers, bytes / 1e9, bytes);
    return {"max_table_gb", buf};
  }
  return {};
}

}  // namespace crawlerlab
