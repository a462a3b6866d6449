#include "runner/sweep_mpi.h"

#include <mpi.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <deque>
#include <thread>

#include "runner/sweep_run.h"
#include "store/sweep.h"

namespace crawlerlab {

namespace {

// Worker -> rank 0: {run just finished or -1, its RunOutcome::Result}; rank 0 -> worker: {run or -1, wait for its lock}.
constexpr int kTagRequest = 1, kTagAssign = 2;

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
                   const std::vector<int>& order, const SweepHooks& hooks) {
  if (mpi.rank() != 0) {
    int done[2] = {-1, 0};
    while (true) {
      MPI_Send(done, 2, MPI_INT, 0, kTagRequest, MPI_COMM_WORLD);
      int job[2];
      MPI_Recv(job, 2, MPI_INT, 0, kTagAssign, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (job[0] < 0) return true;
      const RunOutcome o = execute_sweep_run(dir, g.runs[static_cast<size_t>(job[0])], job[1] != 0, hooks.should_stop);
      done[0] = job[0];
      done[1] = static_cast<int>(o.result);
    }
  }

  struct Item {
    int run;
    bool wait;
  };
  std::deque<Item> queue;
  for (int r : order) queue.push_back({r, false});
  int workers = mpi.size() - 1;
  bool stopped = false;
  // Rank 0 trains too, on a thread that never calls MPI.
  std::thread local;
  std::atomic<bool> local_done{false};
  int local_run = -1;
  RunOutcome local_outcome;

  auto finished = [&](int run, const RunOutcome& o) {
    if (o.result == RunOutcome::Result::busy) {
      queue.push_back({run, true});  // another invocation trains it: wait for it at the end
      return;
    }
    if (hooks.on_outcome) hooks.on_outcome(run, o);
  };

  while (true) {
    bool idle = true;
    if (!stopped && hooks.should_stop && hooks.should_stop()) stopped = true;
    if (local_run >= 0 && local_done.load()) {
      local.join();
      const int run = local_run;
      local_run = -1;
      finished(run, local_outcome);
      idle = false;
    }
    if (local_run < 0 && !stopped && !queue.empty()) {
      const Item it = queue.front();
      queue.pop_front();
      local_run = it.run;
      local_done = false;
      if (hooks.on_start) hooks.on_start(it.run);
      local = std::thread([&, it] {
        local_outcome = execute_sweep_run(dir, g.runs[static_cast<size_t>(it.run)], it.wait, hooks.should_stop);
        local_done = true;
      });
      idle = false;
    }
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, kTagRequest, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      int done[2];
      MPI_Recv(done, 2, MPI_INT, st.MPI_SOURCE, kTagRequest, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (done[0] >= 0) {
        RunOutcome o;
        o.result = static_cast<RunOutcome::Result>(done[1]);
        if (o.result == RunOutcome::Result::failed) o.error = recorded_error(dir, g.runs[static_cast<size_t>(done[0])].name);
        finished(done[0], o);
      }
      int job[2] = {-1, 0};
      if (!stopped && !queue.empty()) {
        job[0] = queue.front().run;
        job[1] = queue.front().wait ? 1 : 0;
        queue.pop_front();
        if (hooks.on_start) hooks.on_start(job[0]);
      } else {
        --workers;  // told to stop: it sends nothing more
      }
      MPI_Send(job, 2, MPI_INT, st.MPI_SOURCE, kTagAssign, MPI_COMM_WORLD);
      idle = false;
    }
    if (workers == 0 && local_run < 0 && (queue.empty() || stopped)) break;
    // Polling, not a blocking receive: Open MPI spins in MPI_Recv and would take a core from training.
    if (idle) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return !stopped;
}

}  // namespace crawlerlab
