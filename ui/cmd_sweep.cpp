// `crawlerlab sweep GRID.toml --out DIR [--jobs J | --shard I/N]` and `crawlerlab sweep merge
// DIR`: many training runs from one grid file, on one machine (--jobs), over MPI (the same
// command under mpirun or srun), or as a job array (--shard). Parsing and composition only;
// the grid is store/sweep_grid.h, the running and the summary store/sweep.h.
#include <csignal>
#include <cstdio>
#include <memory>
#include <optional>

#include "io/atomic_file.h"
#include "store/sweep.h"
#include "store/sweep_grid.h"
#include "ui/cli.h"
#ifdef CRAWLERLAB_WITH_MPI
#include "store/sweep_mpi.h"
#endif

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

struct SweepOptions {
  std::string grid, out, shard, merge_dir;
  int jobs = 1;
  bool jobs_given = false, json = false;
};

// Set by SIGINT and SIGTERM (a batch system's time limit): every run checkpoints and stops.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int) { g_stop = 1; }

std::pair<int, int> parse_shard(const std::string& s) {
  int i = -1, n = 0;
  char rest = 0;
  if (std::sscanf(s.c_str(), "%d/%d%c", &i, &n, &rest) != 2 || n < 1 || i < 0 || i >= n)
    throw UsageError("--shard: expected I/N with 0 <= I < N (e.g. --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT), got '" + s + "'");
  return {i, n};
}

#ifdef CRAWLERLAB_WITH_MPI
using Mpi = MpiSession;
#else
struct Mpi {};  // no MPI in this build: every sweep is one process (and its children)
#endif

int finish(const fs::path& dir, const SweepCounts& c, bool json, const SweepGrid& g) {
  if (json) print_json(sweep_summary_json(dir, g));
  else
    std::printf("sweep %s: %d runs, %d done, %d failed, %d not done; %s\n", dir.c_str(), c.total, c.done, c.failed,
                c.missing, (dir / "summary.csv").c_str());
  return c.failed > 0 || c.missing > 0 ? kExitFailure : kExitOk;
}

int run_merge(const SweepOptions& o) {
  const fs::path dir(o.merge_dir);
  if (!fs::is_regular_file(dir / "grid.toml"))
    throw UsageError("merge: " + dir.string() + " holds no sweep (no grid.toml)");
  const SweepGrid g = read_sweep_grid(dir / "grid.toml", "merge");
  const SweepCounts c = write_sweep_summary(dir, g);
  if (c.missing > 0) std::fprintf(stderr, "crawlerlab: sweep merge: %d of %d runs are not done yet\n", c.missing, c.total);
  return finish(dir, c, o.json, g);
}

// The sweep proper, on this process (and, with `mpi`, on every rank).
int sweep_ranks(const SweepOptions& o, const SweepGrid& g, const std::string& text, const std::vector<int>& mine,
                bool sharded, std::pair<int, int> shard, [[maybe_unused]] Mpi* mpi, bool root) {
  const std::vector<int> order = longest_first(g, mine);
  const fs::path dir(o.out);
  if (root) prepare_sweep_dir(dir, text);
#ifdef CRAWLERLAB_WITH_MPI
  if (mpi) mpi->barrier();  // the folders exist before any rank trains
#endif

  SweepTally tally(g, mine);
  Progress progress(!root, o.json);
  SweepHooks hooks;
  hooks.should_stop = [] { return g_stop != 0; };
  hooks.on_start = [&](int run) {
    tally.started(run);
    progress.update(tally.line());
  };
  hooks.on_outcome = [&](int run, const RunOutcome& out) {
    tally.finished(run, out);
    if (out.result == RunResult::failed)
      std::fprintf(stderr, "sweep: %s failed: %s\n", g.runs[static_cast<size_t>(run)].name.c_str(), out.error.c_str());
    progress.update(tally.line());
  };
  g_stop = 0;
  auto prev_int = std::signal(SIGINT, on_stop_signal);
  auto prev_term = std::signal(SIGTERM, on_stop_signal);
  bool completed = false;
  try {
#ifdef CRAWLERLAB_WITH_MPI
    if (mpi) completed = run_sweep_mpi(*mpi, dir, g, order, hooks);
    else completed = run_sweep_local(dir, g, order, o.jobs, hooks);
#else
    completed = run_sweep_local(dir, g, order, o.jobs, hooks);
#endif
  } catch (...) {
    std::signal(SIGINT, prev_int);
    std::signal(SIGTERM, prev_term);
    throw;
  }
  std::signal(SIGINT, prev_int);
  std::signal(SIGTERM, prev_term);
#ifdef CRAWLERLAB_WITH_MPI
  if (mpi) {
    mpi->barrier();
    completed = mpi->broadcast(completed ? 1 : 0) != 0;
  }
#endif
  if (!completed) {
    if (root) progress.done("interrupted: checkpoints written; the same command continues the sweep");
    return 130;  // the shell's code for a run stopped by a signal
  }
  int code = kExitOk;
  if (root) {
    progress.done(tally.line());
    const SweepCounts now = count_sweep(dir, g);
    if (sharded && now.missing > 0) {
      // Not the last shard: the one that finishes last (or `sweep merge`) writes the summary.
      std::fprintf(stderr, "sweep: shard %d/%d done; %d runs of other shards not done yet (the last shard, or "
                   "`crawlerlab sweep merge %s`, writes the summary)\n", shard.first, shard.second, now.missing, dir.c_str());
      if (o.json) print_json({{"shard", shard.first}, {"shards", shard.second}, {"runs", mine.size()},
                              {"failed", tally.failed()}});
      code = tally.failed() > 0 ? kExitFailure : kExitOk;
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
  if (o.out.empty()) throw UsageError("--out: required (the sweep's folder)");
  if (o.jobs < 1) throw UsageError("--jobs: must be >= 1");
  const bool sharded = !o.shard.empty();
  const std::pair<int, int> shard = sharded ? parse_shard(o.shard) : std::pair<int, int>{0, 1};
  std::string text;
  try {
    text = read_file(o.grid);
  } catch (const FileError& e) {
    throw UsageError(std::string("GRID: ") + e.what());
  }
  // The whole grid is expanded and validated before anything is written.
  const SweepGrid g = parse_sweep_grid(text, o.grid);
  std::vector<int> mine;
  if (sharded) {
    mine = shard_runs(g, shard.first, shard.second);
  } else {
    for (size_t i = 0; i < g.runs.size(); ++i) mine.push_back(static_cast<int>(i));
  }
#ifdef CRAWLERLAB_WITH_MPI
  std::unique_ptr<MpiSession> mpi;
  if (launched_by_mpi_with_peers()) {
    if (o.jobs_given) throw UsageError("--jobs: not under MPI (each rank trains one run at a time: start more ranks)");
    mpi = std::make_unique<MpiSession>();
  }
  const bool root = !mpi || mpi->rank() == 0;
  try {
    return sweep_ranks(o, g, text, mine, sharded, shard, mpi.get(), root);
  } catch (const std::exception& e) {
    if (!mpi) throw;
    // One rank failing alone (e.g. rank 0 cannot write --out) ends all of them.
    std::fprintf(stderr, "crawlerlab: %s\n", e.what());
    mpi->abort(dynamic_cast<const InputError*>(&e) ? kExitUsage : kExitFailure);
  }
#else
  if (launched_by_mpi_with_peers())
    std::fprintf(stderr, "crawlerlab: sweep: built without MPI; this process works alone beside the others (the run locks keep them apart)\n");
  return sweep_ranks(o, g, text, mine, sharded, shard, nullptr, true);
#endif
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
  auto o = std::make_shared<SweepOptions>();
  auto* sub = app.add_subcommand("sweep", "Train every run of a grid file into one folder (--jobs, MPI, or --shard I/N for job arrays)");
  sub->add_option("grid", o->grid, "Grid file: a [sweep] table of lists (the grid), [crawler] and [training] scalars");
  sub->add_option("--out,-o", o->out, "The sweep's folder: runs/<name>/ per run, summary.csv, summary.json");
  sub->add_option_function<int>("--jobs,-j", [o](int j) { o->jobs = j; o->jobs_given = true; },
                                "Runs trained at once on this machine (default 1)");
  sub->add_option("--shard", o->shard, "Train only shard I of N (0-based), e.g. $SLURM_ARRAY_TASK_ID/N");
  sub->add_flag("--json", o->json, "Print summary.json on stdout");
  auto* merge = sub->add_subcommand("merge", "Write DIR/summary.csv and summary.json from the runs there (after --shard jobs)");
  merge->add_option("dir", o->merge_dir, "The sweep's folder")->required();
  merge->add_flag("--json", o->json, "Print summary.json on stdout");
  sub->callback([o, &action, merge] {
    if (merge->parsed()) {
      if (!o->grid.empty() || !o->out.empty() || !o->shard.empty() || o->jobs_given)
        throw UsageError("merge: takes only DIR (and --json)");
      action = [o] { return run_merge(*o); };
    } else {
      action = [o] { return run_sweep(*o); };
    }
  });
}

}  // namespace crawlerlab::cli
