// A sweep across the ranks of MPI_COMM_WORLD (built with CRAWLERLAB_MPI, Open MPI or any MPI).
// Rank 0 hands out batches of runs (runner/sweep_run.h, lane_batches: the seeds of a point
// that train in lanes, or one run) one at a time, longest first, to every rank that asks,
// itself included (a thread of its own trains while its main thread serves); each rank trains
// in its own process and writes its own run folders; rank 0 reports. A rank that dies loses
// only the runs it held: their locks go with it and the next invocation redoes them.
#pragma once

#include <filesystem>
#include <vector>

#include "runner/sweep_jobs.h"
#include "store/sweep_grid.h"

namespace crawlerlab {

// MPI for the life of this object: MPI_Init_thread (funneled: only the main thread calls MPI)
// and MPI_Finalize.
class MpiSession {
 public:
  MpiSession();
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }
  // Waits for every rank.
  void barrier() const;
  // Rank 0's value of `v` on every rank.
  int broadcast(int v) const;
  // Ends every rank with exit code `code`: what a rank that fails alone must do, since
  // MPI_Finalize would wait for ranks that wait for it.
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0, size_ = 1;
};

// Trains the runs `order` over all ranks, in the batches of lane_batches(g, order, lanes)
// (call it on every rank with the same arguments; only rank 0 calls `hooks.on_start` and
// `hooks.on_outcome`). Returns false when stopped by hooks.should_stop on rank 0.
bool run_sweep_mpi(const MpiSession& mpi, const std::filesystem::path& dir, const SweepGrid& g,
                   const std::vector<int>& order, const SweepHooks& hooks, int lanes);

}  // namespace crawlerlab
