// What `reproduce` trains, before any figure is made: every run the chosen figures read, as a
// sweep grid (store/sweep_grid.h) whose run names are the folders under OUT/runs that
// ensure_runs() reads back. So `reproduce` trains like `sweep` does (--jobs processes, a
// job array's --shard I/N, MPI ranks), and its figures only read.
#pragma once

#include <string>
#include <vector>

#include "store/sweep_grid.h"
#include "ui/reproduce/reproduce.h"

namespace crawlerlab::cli {

// Every run the figures named in `figures` (fig2 ... appendix) read, each once, in the order
// the figures first ask for them.
SweepGrid reproduce_grid(const std::vector<std::string>& figures, const ReproduceOptions& o);

}  // namespace crawlerlab::cli
