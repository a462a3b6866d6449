// `crawlerlab sweep GRID.toml --out DIR [--jobs J | --shard I/N]` and `crawlerlab sweep merge
// DIR`: many training runs from one grid file, on one machine (--jobs), over MPI (the same
// command under mpirun or srun), or as a job array (--shard). Parsing and composition only;
// the grid is store/sweep_grid.h, the running runner/ (through ui/sweep_runner.h), the folder
// and its summary store/sweep.h.
#include <algorithm>
#include <cstdio>
#include <memory>
#include <optional>

#include <CLI/CLI.hpp>

#include "io/atomic_file.h"
#include "store/folder_kind.h"
#include "store/sweep.h"
#include "store/sweep_grid.h"
#include "engine/crawler_lanes.h"
#include "ui/cli.h"
#include "ui/field_options.h"
#include "ui/sweep_runner.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

struct SweepOptions {
  std::string grid, out, shard, merge_dir;
  int jobs = 1, lanes = CrawlerLanes::kLanes;
  bool jobs_given = false, json = false, lanes_given = false;
};

int finish(const fs::path& dir, const SweepCounts& c, bool json, const SweepGrid& g) {
  if (json) print_json(sweep_summary_json(dir, g));
  else
    std::printf("sweep %s: %d runs, %d done, %d failed, %d not done; %s\n", dir.c_str(), c.total, c.done, c.failed,
                c.missing, (dir / "summary.csv").c_str());
  return c.failed > 0 || c.missing > 0 ? kExitFailure : kExitOk;
}

int run_merge(const SweepOptions& o) {
  const fs::path dir(o.merge_dir);
  if (folder_kind(dir).kind != FolderKind::sweep || !fs::is_regular_file(dir / "grid.toml"))
    throw UsageError("merge: " + dir.string() + " holds no sweep (no grid.toml)");
  const SweepGrid g = read_sweep_grid(dir / "grid.toml", "merge");
  const SweepCounts c = write_sweep_summary(dir, g);
  if (c.missing > 0) std::fprintf(stderr, "crawlerlab: sweep merge: %d of %d runs are not done yet\n", c.missing, c.total);
  return finish(dir, c, o.json, g);
}

// The sweep proper, on this process (and, with `mpi`, on every rank).
int sweep_ranks(const SweepOptions& o, const SweepGrid& g, const std::string& text, const std::vector<int>& mine,
                bool sharded, std::pair<int, int> shard, [[maybe_unused]] Mpi* mpi, bool root) {
  const fs::path dir(o.out);
  const bool existed = folder_kind(dir).kind != FolderKind::missing;
  if (root) prepare_sweep_dir(dir, text);
#ifdef CRAWLERLAB_WITH_MPI
  if (mpi) mpi->barrier();  // the folders exist before any rank trains
#endif

  const SweepTraining t = train_sweep_runs(dir, g, mine, o.jobs, mpi, root, o.json, o.lanes);
  if (!t.completed) return t.stopped_exit_code();
  int code = kExitOk;
  const bool grid_errors = std::any_of(g.runs.begin(), g.runs.end(), [](const SweepRun& r) { return !r.error.empty(); });
  if (root && !existed && !sharded && !grid_errors && t.trained == 0 && fs::is_empty(dir / "runs")) {
    // Every run failed before saving anything (a full disk, an unstable crawler): a folder this
    // sweep made goes, so that a failed command leaves nothing behind; each failure was printed
    // above. Runs the grid itself refuses (over max_table_gb) keep their status files instead.
    std::error_code ec;
    fs::remove_all(dir, ec);
    std::fprintf(stderr, "crawlerlab: sweep: no run was trained (%d failed); %s removed\n", t.failed, dir.c_str());
    code = kExitFailure;
  } else if (root) {
    const SweepCounts now = count_sweep(dir, g);
    if (sharded && now.missing > 0) {
      // Not the last shard: the one that finishes last (or `sweep merge`) writes the summary.
      std::fprintf(stderr, "sweep: shard %d/%d done; %d runs of other shards not done yet (the last shard, or "
                   "`crawlerlab sweep merge %s`, writes the summary)\n", shard.first, shard.second, now.missing, dir.c_str());
      if (o.json) print_json({{"shard", shard.first}, {"shards", shard.second}, {"runs", mine.size()},
                              {"failed", t.failed}});
      code = t.failed > 0 ? kExitFailure : kExitOk;
    } else {
      code = finish(dir, write_sweep_summary(dir, g), o.json, g);
    }
  }
#ifdef CRAWLERLAB_WITH_MPI
  if (mpi) code = mpi->broadcast(code);
#endif
  return code;
}

int run_sweep(const SweepOptions& o) {
  if (o.grid.empty()) throw UsageError("GRID: required (a grid file), or `sweep merge DIR`");
  if (o.out.empty()) throw UsageError("--out: required (the sweep's folder), and not empty");
  if (o.jobs < 1 || o.jobs > kMaxJobs) throw UsageError("--jobs: must be in 1.." + std::to_string(kMaxJobs));
  check_lanes_option(o.lanes);
  const bool sharded = !o.shard.empty();
  const std::pair<int, int> shard = sharded ? parse_shard(o.shard) : std::pair<int, int>{0, 1};
  const std::string text = read_input_file(o.grid, "GRID");
  // The whole grid is expanded and validated before anything is written.
  const SweepGrid g = parse_sweep_grid(text, o.grid);
  std::vector<int> mine;
  if (sharded) {
    mine = shard_runs(g, shard.first, shard.second);
  } else {
    for (size_t i = 0; i < g.runs.size(); ++i) mine.push_back(static_cast<int>(i));
  }
  // The folder is judged before anything is written: a run folder, another sweep's runs of
  // other configurations or somebody's files are refused whole.
  check_sweep_folder(o.out, g, FolderKind::sweep, "--out");
  const std::unique_ptr<Mpi> mpi = start_mpi_if_launched(o.jobs_given, "sweep");
  const bool root = !mpi || mpi->rank() == 0;
  // One rank failing alone (e.g. rank 0 cannot write --out) ends all of them.
  return on_this_rank(mpi.get(), [&] { return sweep_ranks(o, g, text, mine, sharded, shard, mpi.get(), root); });
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<SweepOptions>();
  auto* sub = app.add_subcommand("sweep", "Train every run of a grid file into one folder (--jobs, MPI, or --shard I/N for job arrays)");
  sub->add_option("grid", o->grid, "Grid file: a [sweep] table of lists (the grid), [crawler] and [training] scalars");
  sub->add_option("--out,-o", o->out, "The sweep's folder: runs/<name>/ per run, summary.csv, summary.json; refused when it is "
                  "another kind of folder or holds a run of another configuration");
  sub->add_option_function<int>("--jobs,-j", [o](int j) { o->jobs = j; o->jobs_given = true; },
                                "Runs trained at once on this machine, 1..1024 (default 1)");
  sub->add_option("--shard", o->shard, "Train only shard I of N (0-based), e.g. $SLURM_ARRAY_TASK_ID/N");
  add_lanes_option(sub, o->lanes, o->lanes_given);
  sub->add_flag("--json", o->json, "Print summary.json on stdout");
  auto* merge = sub->add_subcommand("merge", "Write DIR/summary.csv and summary.json from the runs there (after --shard jobs)");
  merge->add_option("dir", o->merge_dir, "The sweep's folder")->required();
  merge->add_flag("--json", o->json, "Print summary.json on stdout");
  sub->callback([o, &action, merge] {
    if (merge->parsed()) {
      if (!o->grid.empty() || !o->out.empty() || !o->shard.empty() || o->jobs_given || o->lanes_given)
        throw UsageError("merge: takes only DIR (and --json)");
      action = [o] { return run_merge(*o); };
    } else {
      action = [o] { return run_sweep(*o); };
    }
  });
}

}  // namespace crawlerlab::cli
