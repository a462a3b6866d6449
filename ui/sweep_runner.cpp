#include "ui/sweep_runner.h"

#include <csignal>
#include <cstdio>

#include "runner/mpi_launch.h"
#include "runner/progress.h"
#include "runner/sweep_jobs.h"
#include "ui/cli.h"

namespace crawlerlab::cli {

namespace fs = std::filesystem;

namespace {

// Set by SIGINT and SIGTERM (a batch system's time limit): every run checkpoints and stops.
volatile std::sig_atomic_t g_stop = 0;
extern "C" void on_stop_signal(int sig) { g_stop = sig; }

// Catches SIGINT and SIGTERM for its lifetime and restores the handlers before it.
class StopSignals {
 public:
  StopSignals() : int_(std::signal(SIGINT, on_stop_signal)), term_(std::signal(SIGTERM, on_stop_signal)) { g_stop = 0; }
  ~StopSignals() {
    std::signal(SIGINT, int_);
    std::signal(SIGTERM, term_);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  void (*int_)(int);
  void (*term_)(int);
};

}  // namespace

std::pair<int, int> parse_shard(const std::string& s) {
  int i = -1, n = 0;
  char rest = 0;
  if (std::sscanf(s.c_str(), "%d/%d%c", &i, &n, &rest) != 2 || n < 1 || i < 0 || i >= n)
    throw UsageError("--shard: expected I/N with 0 <= I < N (e.g. --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT), got '" + s + "'");
  return {i, n};
}

std::unique_ptr<Mpi> start_mpi_if_launched([[maybe_unused]] bool jobs_given, [[maybe_unused]] const std::string& command) {
  if (!launched_by_mpi_with_peers()) return nullptr;
#ifdef CRAWLERLAB_WITH_MPI
  if (jobs_given) throw UsageError("--jobs: not under MPI (each rank trains one run at a time: start more ranks)");
  return std::make_unique<Mpi>();
#else
  std::fprintf(stderr, "crawlerlab: %s: built without MPI; this process works alone beside the others (the run locks keep them apart)\n",
               command.c_str());
  return nullptr;
#endif
}

int on_this_rank([[maybe_unused]] Mpi* mpi, const std::function<int()>& body) {
  try {
    return body();
  } catch (const std::exception& e) {
#ifdef CRAWLERLAB_WITH_MPI
    if (!mpi) throw;
    std::fprintf(stderr, "crawlerlab: %s\n", e.what());
    mpi->abort(dynamic_cast<const InputError*>(&e) ? kExitUsage : kExitFailure);
#else
    throw;
#endif
  }
}

SweepTraining train_sweep_runs(const fs::path& dir, const SweepGrid& g, const std::vector<int>& mine, int jobs,
                               [[maybe_unused]] Mpi* mpi, bool root, bool sparse, int lanes) {
  const std::vector<int> order = longest_first(g, mine);
  // Runs train at once on this many slots (rank 0 trains too under MPI).
  const int slots = mpi ? mpi->size() : jobs;
  SweepTally tally(g, mine, slots);
  Progress progress(!root, sparse);
  SweepHooks hooks;
  hooks.should_stop = [] { return g_stop != 0; };
  // The line is shown once the slots are filled: shown at each start, the throttle keeps one
  // with a slot still empty.
  hooks.on_start = [&](const std::vector<int>& runs) {
    tally.started(runs);
    if (tally.running() >= slots || tally.all_started()) progress.update(tally.line());
  };
  hooks.on_outcome = [&](int run, const RunOutcome& out) {
    tally.finished(run, out);
    if (out.result == RunOutcome::Result::failed)
      std::fprintf(stderr, "sweep: %s failed: %s\n", g.runs[static_cast<size_t>(run)].name.c_str(), out.error.c_str());
    // While runs wait, the next start follows at once and shows the line with its slot filled
    // (shown here, it would say one running too few, and the throttle would keep it).
    if (tally.all_started()) progress.update(tally.line());
  };
  SweepTraining t;
  {
    const StopSignals signals;
#ifdef CRAWLERLAB_WITH_MPI
    if (mpi) t.completed = run_sweep_mpi(*mpi, dir, g, order, hooks, lanes);
    else t.completed = run_sweep_local(dir, g, order, jobs, hooks, lanes);
#else
    t.completed = run_sweep_local(dir, g, order, jobs, hooks, lanes);
#endif
  }
#ifdef CRAWLERLAB_WITH_MPI
  if (mpi) {
    mpi->barrier();
    t.completed = mpi->broadcast(t.completed ? 1 : 0) != 0;
  }
#endif
  if (root) progress.done(t.completed ? tally.line() : "interrupted: checkpoints written; the same command continues");
  t.signal = g_stop != 0 ? static_cast<int>(g_stop) : SIGINT;
  t.trained = tally.trained();
  t.failed = tally.failed();
  return t;
}

}  // namespace crawlerlab::cli
