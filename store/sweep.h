// A sweep folder on disk: its layout, the status of each run, and its summary. Every run is an
// ordinary run folder; what the sweep adds beside them is bookkeeping that any number of
// processes, on any number of machines sharing the folder, can use at once (the processes
// themselves, their locks and their progress are runner/'s):
//
//   DIR/.crawlerlab-sweep    the marker of a sweep folder (store/folder_kind.h)
//   DIR/.lock                flock()ed while a process writes grid.toml or the summaries
//   DIR/grid.toml            the grid as last given (what `sweep merge DIR` reads)
//   DIR/runs/<name>/         one run folder per run (store/run_folder.h), whose own lock is
//                            held while a process trains it: no run is trained twice
//   DIR/status/<name>.json   how the run last ended: done (with its peak memory) or failed (why)
//   DIR/summary.csv, .json   one row per run, written at the end (or by `sweep merge`)
//
// A run is complete when its folder holds summary.json; anything else is (re)done: resumed from
// its checkpoint, or restarted when there is none. Results never depend on which process
// trains a run or in which order: a run's seed comes from the grid alone.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "store/folder_kind.h"
#include "store/sweep_grid.h"

namespace crawlerlab {

// Refuses, with InputError naming `option`, a `dir` that is neither missing, empty, nor a
// folder of `kind` (sweep or reproduce), and one that holds a run of `g` with another
// configuration (naming the first field that differs). Writes nothing.
void check_sweep_folder(const std::filesystem::path& dir, const SweepGrid& g, FolderKind kind, const std::string& option);
// Creates DIR, its folders runs/ and status/ and the marker of `kind`, and returns what it
// made (for undo_made); on failure removes it again and throws InputError naming `option`.
std::vector<std::filesystem::path> make_sweep_folders(const std::filesystem::path& dir, FolderKind kind,
                                                      const std::string& option);
// Removes the paths make_sweep_folders made.
void undo_made(const std::vector<std::filesystem::path>& made);
// Creates DIR, its folders and DIR/grid.toml (`grid_text`); throws InputError naming `option`.
void prepare_sweep_dir(const std::filesystem::path& dir, std::string_view grid_text, const std::string& option = "--out");

// The folder of run `r` in the sweep `dir`: DIR/runs/<name>.
std::filesystem::path sweep_run_dir(const std::filesystem::path& dir, const SweepRun& r);
// Records in DIR/status that run `r` failed with `error`.
void record_run_failed(const std::filesystem::path& dir, const SweepRun& r, const std::string& error);
// Records in DIR/status that run `r` was trained here, peaking at `peak_memory_bytes`, and by
// which host and process (for the curious and for tests: not part of any result).
void record_run_trained(const std::filesystem::path& dir, const SweepRun& r, long long peak_memory_bytes);
// Records in DIR/status that run `r` is done, its peak memory unknown, unless it says so already
// (a process killed between the run's summary.json and its status left none, or half of one).
void record_run_complete(const std::filesystem::path& dir, const SweepRun& r);
// Removes what killed writers of run `r`'s status left; call it under the run's lock.
void remove_status_temporaries(const std::filesystem::path& dir, const SweepRun& r);

// Where the sweep stands on disk.
struct SweepCounts {
  int total = 0, done = 0, failed = 0, missing = 0;
  int failed_memory = 0;  // of the failed: their Q tables outgrew max_table_gb
};
// Whether a failed run's error says its Q tables outgrew max_table_gb (up front or while training).
bool is_memory_failure(const std::string& error);
// The error that DIR/status/<name>.json records for a failed run; "" when it records no
// failure, or is missing or unreadable.
std::string recorded_error(const std::filesystem::path& dir, const std::string& name);
// Counts the runs of `g` that `dir` holds complete, failed, or neither yet.
SweepCounts count_sweep(const std::filesystem::path& dir, const SweepGrid& g);
// Writes DIR/summary.csv and DIR/summary.json (one row per run of `g`, in grid order) and
// returns the counts. The last two CSV columns, wall_seconds and peak_memory_mb, are the only
// ones that differ between two sweeps of the same grid.
SweepCounts write_sweep_summary(const std::filesystem::path& dir, const SweepGrid& g);
// The summary.json document of `dir` as it stands.
nlohmann::json sweep_summary_json(const std::filesystem::path& dir, const SweepGrid& g);

}  // namespace crawlerlab
