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
// The member of a (const or mutable) TrainParams a row describes (FieldAccess).
#define REF(member) [](auto& p) { return &p.member; }
const std::array<F, 27> kTrainFields = {{
    {.name = "arch", .ref = [](auto& p) { return choice_ref(&p.arch, arch_names()); },
     .help = "Architecture (docs/model.md, \"Architectures\")", .min = 0, .max = 0},
    {.name = "centers", .ref = REF(centers), .help = "Control centres K (cc, cc-hive; must divide Ns)", .min = 0,
     .max = 4096},
    {.name = "seed", .ref = REF(seed), .help = "The run's one random seed (default 1)", .min = 0,
     .max = 18446744073709551615.0},
    {.name = "gamma", .ref = REF(gamma), .help = "Discount factor", .min = 0, .max = 1, .max_open = true},
    {.name = "init", .ref = [](auto& p) { return choice_ref(&p.init, q_init_names()); },
     .help = "Initial Q: shared (one draw per kind of agent, copied: the authors' code) or independent", .min = 0,
     .max = 0},
    {.name = "epsilon_start", .ref = REF(schedule.epsilon_start), .help = "Exploration rate at episode 1", .min = 0,
     .max = 1},
    {.name = "epsilon_end", .ref = REF(schedule.epsilon_end), .help = "Exploration rate from schedule_episodes on",
     .min = 0, .max = 1},
    {.name = "alpha_start", .ref = REF(schedule.alpha_start), .help = "Learning rate at episode 1", .min = 0, .max = 1},
    {.name = "alpha_end", .ref = REF(schedule.alpha_end), .help = "Learning rate from schedule_episodes on", .min = 0,
     .max = 1},
    {.name = "schedule_episodes", .ref = REF(schedule.episodes),
     .help = "Episodes over which the rates decrease linearly", .min = 1, .max = kMaxEpisodes},
    {.name = "max_episodes", .ref = REF(max_episodes), .help = "Episodes per attempt", .min = 1, .max = kMaxEpisodes},
    {.name = "max_attempts", .ref = REF(max_attempts), .help = "Attempts (retries with longer episodes) before giving up",
     .min = 1, .max = 1000},
    {.name = "steps_per_episode", .ref = REF(steps_per_episode),
     .help = "Steps per training episode (0: the architecture's default)", .min = 1, .max = kMaxSteps},
    {.name = "retry_extra_steps", .ref = REF(retry_extra_steps),
     .help = "Steps added to each episode on a retry (0: default)", .min = 0, .max = kMaxSteps},
    {.name = "retry_keeps_tables", .ref = REF(retry_keeps_tables),
     .help = "A retry keeps the learned Q values and restarts the schedule (a variant; the paper draws new tables)",
     .min = 0, .max = 0, .option = "--retry-keeps-tables"},
    {.name = "plateau_start", .ref = REF(plateau.start), .help = "First episode of the plateau test", .min = 1,
     .max = kMaxEpisodes},
    {.name = "plateau_window", .ref = REF(plateau.window), .help = "Episodes per mean of the plateau test", .min = 1,
     .max = kMaxEpisodes},
    {.name = "plateau_threshold", .ref = REF(plateau.threshold),
     .help = "Plateau when the rounded distance is <= this (0: default)", .min = 0, .max = kInf, .min_open = true,
     .max_open = true},
    {.name = "plateau_decimals", .ref = REF(plateau.decimals),
     .help = "Decimals the plateau distance is rounded to (< 0: the threshold's, 2 for 0.01, 3 for 0.005)", .min = 0,
     .max = 15},
    {.name = "exploration_episodes", .ref = REF(exploration_episodes), .help = "Episodes of the policy-exploration phase",
     .min = 0, .max = kMaxEpisodes},
    {.name = "exploration_steps", .ref = REF(exploration_steps), .help = "Steps per exploration episode (0: default)",
     .min = 1, .max = kMaxSteps},
    {.name = "exploration_alpha", .ref = REF(exploration_alpha), .help = "Learning rate while exploring (< 0: default)",
     .min = 0, .max = 1},
    {.name = "exploration_epsilon", .ref = REF(exploration_epsilon),
     .help = "Exploration rate while exploring (< 0: default)", .min = 0, .max = 1},
    {.name = "eval_steps", .ref = REF(eval_steps), .help = "Greedy steps of each policy's evaluation", .min = 1,
     .max = kMaxSteps},
    {.name = "best_count", .ref = REF(best_count),
     .help = "Policies in the best-half statistics (at most exploration_episodes + 1: the policies a run stores)",
     .min = 1, .max = kMaxEpisodes + 1},
    {.name = "max_table_gb", .ref = REF(max_table_gb),
     .help = "Largest memory the Q tables may hold, in GB (checked as keyed tables write visited rows)", .min = 0,
     .max = kInf, .min_open = true},
    {.name = "checkpoint_seconds", .ref = REF(checkpoint_seconds), .help = "Seconds between checkpoints", .min = 0,
     .max = kInf, .max_open = true},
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
  if (takes_centers(p.arch) && p.centers == 0)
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
