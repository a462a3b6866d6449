#include "runner/sweep_mpi.h"

#include <mpi.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <stdexcept>
#include <thread>

#include "engine/crawler_lanes.h"
#include "runner/sweep_run.h"
#include "store/sweep.h"

namespace crawlerlab {

namespace {

constexpr int kTagRequest = 1, kTagAssign = 2;
constexpr int kMost = CrawlerLanes::kLanes;
// Rank 0 -> worker: a batch to train ({count (0: no more), wait for its locks, its runs}).
struct Assignment {
  int count = 0, wait = 0;
  int runs[kMost] = {};
};
// Worker -> rank 0: the batch just trained ({count (0: none yet), its runs, their
// RunOutcome::Result}), which asks for the next one.
struct Report {
  int count = 0;
  int runs[kMost] = {}, results[kMost] = {};
};
constexpr int kAssignmentInts = static_cast<int>(sizeof(Assignment) / sizeof(int));
constexpr int kReportInts = static_cast<int>(sizeof(Report) / sizeof(int));

// The runs of a batch, as execute_sweep_runs takes them.
std::vector<const SweepRun*> batch_runs(const SweepGrid& g, const std::vector<int>& batch) {
  std::vector<const SweepRun*> runs;
  for (int r : batch) runs.push_back(&g.runs[static_cast<size_t>(r)]);
  return runs;
}

}  // namespace

MpiSession::MpiSession() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

MpiSession::~MpiSession() { MPI_Finalize(); }

void MpiSession::barrier() const { MPI_Barrier(MPI_COMM_WORLD); }

void MpiSession::abort(int code) const {
  MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);  // MPI_Abort does not return; this keeps [[noreturn]] honest
}

int MpiSession::broadcast(int v) const {
  MPI_Bcast(&v, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return v;
}

bool run_sweep_mpi(const MpiSession& mpi, const std::filesystem::path& dir, const SweepGrid& g,
                   const std::vector<int>& order, const SweepHooks& hooks, int lanes) {
  if (mpi.rank() != 0) {
    Report done;
    while (true) {
      MPI_Send(&done, kReportInts, MPI_INT, 0, kTagRequest, MPI_COMM_WORLD);
      Assignment job;
      MPI_Recv(&job, kAssignmentInts, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (job.count == 0) return true;
      const std::vector<int> batch(job.runs, job.runs + job.count);
      const std::vector<RunOutcome> o = execute_sweep_runs(dir, batch_runs(g, batch), job.wait != 0, hooks.should_stop, lanes);
      done.count = job.count;
      for (int i = 0; i < job.count; ++i) {
        done.runs[i] = job.runs[i];
        done.results[i] = static_cast<int>(o[static_cast<size_t>(i)].result);
      }
    }
  }

  struct Item {
    std::vector<int> runs;
    bool wait;
  };
  std::deque<Item> queue;
  for (auto& b : lane_batches(g, order, lanes, mpi.size())) queue.push_back({std::move(b), false});
  int workers = mpi.size() - 1;
  bool stopped = false;
  // Rank 0 trains too, on a thread that never calls MPI.
  std::thread local;
  std::atomic<bool> local_done{false};
  std::vector<int> local_batch;
  std::vector<RunOutcome> local_outcomes;

  auto finished = [&](int run, const RunOutcome& o) {
    if (o.result == RunOutcome::Result::busy) {
      queue.push_back({{run}, true});  // another invocation trains it: wait for it at the end
      return;
    }
    if (hooks.on_outcome) hooks.on_outcome(run, o);
  };
  auto started = [&](const Item& it) {
    if (hooks.on_start) hooks.on_start(it.runs);
  };

  while (true) {
    bool idle = true;
    if (!stopped && hooks.should_stop && hooks.should_stop()) stopped = true;
    if (!local_batch.empty() && local_done.load()) {
      local.join();
      const std::vector<int> batch = std::move(local_batch);
      local_batch.clear();
      for (size_t i = 0; i < batch.size(); ++i) finished(batch[i], local_outcomes[i]);
      idle = false;
    }
    if (local_batch.empty() && !stopped && !queue.empty()) {
      const Item it = queue.front();
      queue.pop_front();
      local_batch = it.runs;
      local_done = false;
      started(it);
      local = std::thread([&, it] {
        local_outcomes = execute_sweep_runs(dir, batch_runs(g, it.runs), it.wait, hooks.should_stop, lanes);
        local_done = true;
      });
      idle = false;
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      Report done;
      MPI_Recv(&done, kReportInts, MPI_INT, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      for (int i = 0; i < done.count; ++i) {
        RunOutcome o;
        o.result = static_cast<RunOutcome::Result>(done.results[i]);
        if (o.result == RunOutcome::Result::failed) o.error = recorded_error(dir, g.runs[static_cast<size_t>(done.runs[i])].name);
        finished(done.runs[i], o);
      }
      Assignment job;
      if (!stopped && !queue.empty()) {
        const Item it = queue.front();
        queue.pop_front();
        if (it.runs.size() > static_cast<size_t>(kMost)) throw std::logic_error("run_sweep_mpi: a batch of more than 8 runs");
        job.count = static_cast<int>(it.runs.size());
        job.wait = it.wait ? 1 : 0;
        std::copy(it.runs.begin(), it.runs.end(), job.runs);
        started(it);
      } else {
        --workers;  // told to stop: it sends nothing more
      }
      MPI_Send(&job, kAssignmentInts, MPI_INT, st.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
      idle = false;
    }
    if (workers == 0 && local_batch.empty() && (queue.empty() || stopped)) break;
    // Polling, not a blocking receive: Open MPI spins in MPI_Recv and would take a core from training.
    if (idle) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return !stopped;
}

}  // namespace crawlerlab
