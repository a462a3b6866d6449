// A sweep grid: a TOML document whose [sweep] table lists the values each varied field takes
// (their cartesian product, or an explicit `runs = [...]` list of points, or both crossed),
// `seeds = S` runs per point and a `base_seed`; [crawler] and [training] hold the fields every
// run shares, with the names of a run's config.toml. Parsing is a pure function of the text:
// it expands, resolves and validates every run, so a bad grid fails before anything trains.
//
//   [sweep]
//   arch = ["hive", "cc"]       # a list: one grid axis
//   suckers = [6, 8]
//   centers = 2                 # a scalar: every point (applies to cc, cc-hive only)
//   seeds = 2                   # runs per point (default 1)
//   base_seed = 1               # default 1
//   common_seeds = ["mass"]     # varied fields left out of the seeds (default none): points that
//                               # differ only in them share their seeds, so their runs pair up
//   [training]
//   max_episodes = 1500
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "learning/train_params.h"
#include "store/run_naming.h"  // run_name, run_seed, sweep_value_text: how runs are named and seeded

namespace crawlerlab {

// One run of a sweep: a point of the grid and one of its seeds.
struct SweepRun {
  std::string name;   // its folder under DIR/runs: run_name(params, the point's varied fields),
                      // e.g. "cc-ns6-k2-mass0.5-seed<seed>"
  int point = 0;      // index of its point in the grid
  int seed_index = 0; // 0 .. seeds-1
  std::vector<std::string> varied;  // the fields its point sets (arch, suckers, centers and the grid's others)
  TrainParams params;     // resolved and validated, its seed run_seed(base_seed, point, the varied
                          // fields but common_seeds, seed_index)
  std::string error;      // not empty: the run can never train (e.g. its tables exceed max_table_gb)
  double cost = 0;        // expected work, in arbitrary units: orders and balances runs
};

struct SweepGrid {
  int seeds = 1;
  std::uint64_t base_seed = 1;
  std::vector<std::string> common_seeds;  // varied fields no run's seed depends on (sorted)
  std::vector<std::string> columns;  // the fields a summary shows per run: arch, suckers, centers, then the varied ones
  std::vector<SweepRun> runs;        // point-major, seed-minor
};

// The most runs a grid may expand to (a bigger one is certainly a typo).
inline constexpr std::size_t kMaxSweepRuns = 100000;

// (grid text, a name for messages) => the validated grid; throws InputError naming the field
// ("sweep.suckers", "training.max_episodes", ...) for unknown fields, lists where a scalar is
// required, empty grids, seeds < 1, and any run whose parameters fail validate().
SweepGrid parse_sweep_grid(std::string_view text, const std::string& name);
// Reads and parses a grid file; throws InputError naming `option` when it cannot be read.
SweepGrid read_sweep_grid(const std::filesystem::path& path, const std::string& option);

// The first run under DIR/runs named by the sweep's former scheme (ARCH-nsN[-kK][-FIELDVALUE...]-sI
// for seed index I, seeded by a hash of the point's text), as "DIR/runs/NAME holds ...: FIRST
// DIFFERENCE" against the run that now takes its place; "" when there is none: what
// check_sweep_folder is to refuse, so that no folder mixes the two schemes.
std::string former_scheme_run(const std::filesystem::path& dir, const SweepGrid& g);

// A run's expected work, in arbitrary units (expected steps, retries included, times suckers):
// what orders and balances runs, and what the sweep's ETA starts from.
double run_cost(const TrainParams& p);

// The run indices, most expensive first (ties in grid order): the order runs are handed out.
std::vector<int> longest_first(const SweepGrid& g, const std::vector<int>& runs);
// Shard `shard` of `shards`: a fixed assignment balanced by expected cost (longest first, each
// run to the least loaded shard), the same for every shard that computes it.
std::vector<int> shard_runs(const SweepGrid& g, int shard, int shards);

}  // namespace crawlerlab
