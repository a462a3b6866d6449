// Trained runs that the figures share. Each (architecture, Ns, K, quick) gets one Trainer run
// folder under OUT/runs/, seeded from the base seed and the spec alone, so fig3, fig4, fig5,
// fig6 and fig2 read the same trainings, and a reproduce that was interrupted resumes: complete
// runs are read back, interrupted ones continue from their checkpoint.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "learning/policy_set.h"
#include "learning/train_params.h"
#include "learning/trainer.h"
#include "ui/reproduce/reproduce.h"

namespace crawlerlab::cli {

// A trained run read back: what a figure reads from one completed run.
struct TrainedRun {
  TrainParams params;
  std::filesystem::path dir;
  PolicySet policies;            // unique policies, multiplicities, velocities
  BestStats best;                // over params.best_count
  int converged_episode = -1;    // -1: no plateau in any attempt
  int attempts = 1;
  long long learning_steps = 0;
  double training_policy_velocity = 0;  // the greedy policy training ended with (NaN: not recorded)
  int collapse_episode = -1;     // first exploration episode below half of it; -1: none
  double learning_seconds = 0;   // wall time of training + exploration (all sessions)
  double eval_seconds = 0;       // wall time of evaluating the unique policies (this session)
  bool reused = false;           // read back from an earlier reproduce
  std::string skipped;           // not empty: not trained, and why (its tables outgrew the memory
                                 // this machine allows); every other field is then unset

  // The fastest unique policy.
  const StoredPolicy& best_policy() const { return policies.policies()[static_cast<size_t>(policies.best())]; }
};

// The training parameters of a reproduce run (the paper's protocol; shortened under --quick),
// with CPG periodicity N = `wavelength` (0: N = Ns), the `seed_index`-th of its seeds (0: the
// seed of a reproduce without --seeds) by run_seed (store/run_naming.h). Its folder is
// run_name(p, {}, "quick") under --quick, run_name(p) without.
TrainParams reproduce_train_params(const ArchSpec& arch, const ReproduceOptions& o, int wavelength = 0, int seed_index = 0);
// Trains (or reads back, or resumes) every spec at CPG periodicity `wavelength` (0: N = Ns),
// `o.jobs` at a time; results in spec order. A run whose Q tables would hold more than this
// machine allows (reproduce_memory_gb) is skipped, its result saying why, with `may_skip`; an
// error without.
std::vector<TrainedRun> ensure_runs(const std::vector<ArchSpec>& specs, const ReproduceOptions& o, int wavelength = 0,
                                    int seed_index = 0, bool may_skip = false);
// Every spec over its seeds (fig3_seeds(spec, o)): result[i][k] is spec i's k-th seed, seed
// index 0 first; skipped runs as in ensure_runs.
std::vector<std::vector<TrainedRun>> ensure_runs_over_seeds(const std::vector<ArchSpec>& specs, const ReproduceOptions& o,
                                                            bool may_skip = false);
// The memory a reproduce run's Q tables may hold, in GB: max_table_gb's default (8), or half of
// this machine's physical memory when that is less.
double reproduce_memory_gb();
// Reads a run folder's learning_curve.csv.
std::vector<CurveRow> read_learning_curve(const std::filesystem::path& dir);
// A short label for plots and tables: "hive", "cc K=2", "central".
std::string arch_label(const ArchSpec& a);
// A label as part of a file name: spaces and '=' become '_' ("cc K=2" -> "cc_K_2").
std::string file_tag(std::string label);

}  // namespace crawlerlab::cli
