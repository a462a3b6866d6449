// What `reproduce` trains: its options, and the points (architecture, Ns, K) and seeds each
// figure reads. No GL: the plan (plan.h) and the tests use it alone.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "learning/architecture.h"

namespace crawlerlab::cli {

// What every figure needs to know.
struct ReproduceOptions {
  std::filesystem::path out;  // OUT/<figure>/ gets the figure's files
  bool quick = false;         // fewer points and seeds: minutes, for tests and demos
  int jobs = 1;               // worker threads for independent runs
  std::uint64_t seed = 1;     // base seed; each run derives its own
  // Independent trainings of each Fig. 3 point (seed index 0 is the one run of seeds = 1), by
  // tier (fig3_seeds): the points the paper's claims compare get `seeds`, the others
  // `seeds_rest`, the largest tables `seeds_big`; never more than `seeds`.
  int seeds = 1, seeds_rest = 1, seeds_big = 1;
  double max_table_gb = 8;    // memory each run's Q tables may hold (cli: reproduce_memory_gb() by default)
  int width = 0, height = 0;  // every plot's size (--size); 0: each figure's own
  double font_scale = 1;      // text on top of the figure's scale (--font-scale)
};

// The Ns values of Fig. 3.
std::vector<int> fig3_suckers(bool quick);
// Every run Fig. 3 needs (architecture, Ns, K).
std::vector<ArchSpec> fig3_specs(bool quick);
// How many seeds `o` trains of the Fig. 3 point `a`: o.seeds for hive, distributed, cc K=2 and
// central at Ns <= 12 and distributed at 15 (the comparisons of the paper's claims), o.seeds_big
// for central beyond 12 and control centres of 15 suckers or more, o.seeds_rest for the others.
int fig3_seeds(const ArchSpec& a, const ReproduceOptions& o);
// The Ns = 12 runs that Figs. 2, 4, 5 and 6 analyse (one per architecture; a subset of Fig. 3's).
std::vector<ArchSpec> ns12_specs(bool quick);

// The architectures the appendix trains at CPG periodicities N != Ns (Ns = 12), and those N.
std::vector<ArchSpec> periodicity_learners(bool quick);
std::vector<int> periodicity_wavelengths(bool quick);
// How many seeds `o` trains of each appendix learner at each N: as many as Fig. 3's other points.
int periodicity_seeds(const ReproduceOptions& o);

}  // namespace crawlerlab::cli
