// A training run on disk. Every command that writes or reads a run goes through here: `train`,
// `eval`, `sweep`, `reproduce`, `--policy DIR` / `--run DIR`, the Python module; the lab trains
// in memory instead. Writers take the folder with HeldRun::hold, which decides its state (the
// one lifecycle: fresh, unstarted, resumable, complete, another configuration, another kind of
// folder, busy) and holds its lock while they write.
//
//   .crawlerlab-run     the marker of a run folder (store/folder_kind.h), written first
//   .lock               flock()ed by the one process that writes the run; holds its pid
//   INCOMPLETE          written next, removed last: says how to continue a run not finished
//   config.toml         the resolved configuration ([crawler], [training])
//   learning_curve.csv  phase, attempt, episode, steps, epsilon, alpha, G_0 .. G_{T-1}; written
//                       with every checkpoint
//   checkpoint.bin      the trainer's state at the last checkpoint (also inside an episode), with
//                       a digest of config.toml and a CRC-32; the first comes after 2 s, then
//                       every checkpoint_seconds; removed when the run completes
//   policies.csv        id, multiplicity, velocity, first_episode (0 = end of training)
//   policies.npy        int32 (unique policies x all table rows): greedy action of each row
//   q_table_<t>.npy     final Q of table t (states x actions; a keyed table: its visited rows,
//   q_table_<t>_states.npy  and which states they are)
//   best_policy.json    the fastest policy as a policy file (store/policy_file.h)
//   summary.json        RunSummary; written last, so its presence marks a complete run
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <exception>
#include <optional>
#include <string>
#include <vector>

#include "learning/policy_set.h"
#include "learning/train_params.h"
#include "io/errors.h"
#include "io/file_lock.h"
#include "store/run_summary.h"
#include "learning/trainer.h"
#include "store/audience.h"

namespace crawlerlab {

// Progress of a run being trained into a folder, after each episode.
struct EpisodeInfo {
  const EpisodeReport* report = nullptr;
  double steps_per_second = 0;  // learning steps per wall second in this session
  double eta_seconds = 0;       // to the end of the run if it converges at the earliest
  int lanes = 1;                // runs that played the episode together in lanes; 1 alone
};

struct TrainHooks {
  std::function<void(const EpisodeInfo&)> on_episode;  // after every episode
  std::function<bool()> should_stop;                   // polled every few milliseconds
};

enum class TrainStatus { done, interrupted };

class RunFolder;

// One run of train_runs(): its folder and its trainer (new, or resumed from the folder).
struct RunJob {
  const RunFolder* folder = nullptr;
  Trainer* trainer = nullptr;
  // A trainer train_runs() made in place of the one given (trainer points at it): a run whose
  // lanes failed starts again alone from its last checkpoint.
  std::unique_ptr<Trainer> replaced;
  TrainStatus status = TrainStatus::interrupted;
  std::exception_ptr error;  // what ended the run when it failed; null otherwise
};

// How train_runs() reports and asks.
struct RunsHooks {
  std::function<void(int job, const EpisodeInfo&)> on_episode;  // after every episode of a run
  std::function<bool()> should_stop;                            // polled every few milliseconds
};

// Trains every job to its end, as RunFolder::train trains one: checkpoints, stops, results.
// Runs of one point (the same parameters but the seed, at the same step of training) play
// their training phase up to `lanes` at a time in the lanes of one CrawlerLanes
// (learning/trainer_lanes.h), each bit for bit what it is alone, and their exploration too,
// once every run that may join it has reached its start; every other episode plays alone. A
// run that throws fails alone (its error is kept, the others go on); where lanes throw, each
// of their runs starts again alone from its last checkpoint. Returns false when stopped.
bool train_runs(std::vector<RunJob>& jobs, int lanes, const RunsHooks& hooks = {});

class RunFolder {
 public:
  // Starts a new run in `dir` (created, with parents): refuses a folder that already holds a
  // run, then writes config.toml. Throws InputError naming `option`; the refusal and INCOMPLETE
  // say how to continue a run in the words of `audience`.
  static RunFolder create(const std::filesystem::path& dir, const TrainParams& p, const std::string& option = "--out",
                          Audience audience = Audience::cli);
  // Opens the run in `dir` and reads its config.toml; throws InputError naming `option` for a
  // missing folder or a folder that holds no run.
  static RunFolder open(const std::filesystem::path& dir, const std::string& option);

  const std::filesystem::path& dir() const { return dir_; }
  const TrainParams& params() const { return params_; }
  // True when summary.json is there: every result file is complete.
  bool complete() const;
  bool has_checkpoint() const;
  // For a folder that is not complete: what it holds and what to do ("holds an unfinished run
  // (INCOMPLETE): continue it with ...", the command in the words of `audience`).
  std::string incomplete_message(Audience audience = Audience::cli) const;
  std::filesystem::path best_policy_path() const { return dir_ / "best_policy.json"; }
  // summary.json, as the command line prints it with --json.
  std::filesystem::path summary_path() const { return dir_ / "summary.json"; }

  // Trains `t` (fresh, or resumed from this folder) to its end, checkpointing every
  // checkpoint_seconds and when hooks.should_stop() says so (within an episode too: it is polled
  // every few milliseconds); writes every result at the end. Rethrows what training throws.
  TrainStatus train(Trainer& t, const TrainHooks& hooks = {}) const;
  // The trainer at this folder's checkpoint; throws FileError when it is missing, corrupt or
  // of another configuration, and leaves the file as it is.
  std::unique_ptr<Trainer> resume() const;

  // What a completed run holds: its summary, its policies with their counts and velocities.
  RunSummary read_summary() const;
  PolicySet read_policies() const;
  std::vector<CurveRow> read_curve() const;

 private:
  RunFolder(std::filesystem::path dir, TrainParams p) : dir_(std::move(dir)), params_(std::move(p)) {}
  friend bool train_runs(std::vector<RunJob>& jobs, int lanes, const RunsHooks& hooks);
  // The first checkpoint comes early, so that a run killed in its first minute, or a disk that
  // is full, is known within seconds; later ones every checkpoint_seconds.
  static constexpr double kFirstCheckpointSeconds = 2;
  void write_checkpoint(const Trainer& t) const;
  // Writes every result of the finished `t`, then removes the checkpoint and INCOMPLETE.
  void complete_run(const Trainer& t, double wall_seconds) const;
  void write_curve(const Trainer& t) const;
  void write_results(const Trainer& t, double wall_seconds) const;

  std::filesystem::path dir_;
  TrainParams params_;
};

// What a path is to a command that writes a run of a configuration.
enum class RunState {
  fresh,         // nothing there, or an empty folder: a new run starts there
  unstarted,     // a run of this configuration stopped before its first checkpoint: nothing saved
  resumable,     // a run of this configuration with a checkpoint
  complete,      // a run of this configuration with every result
  other_config,  // a run of another configuration
  other_kind,    // no run folder: a sweep's or reproduce's folder, a file, a link, other files
  busy,          // another process writes it
};

struct RunInspection {
  RunState state = RunState::fresh;
  std::string detail;  // other_config: the first field that differs; other_kind: what it is
  long holder = 0;     // busy: the process id of the writer, 0 when unknown
};

// What `dir` holds for a run of `p` (null: whatever configuration the folder has). Reads only;
// follows no link. A folder whose lock another process holds is busy; a reader that only asks
// whether the results are there (`see_lock` false) is told what the files say.
RunInspection inspect_run(const std::filesystem::path& dir, const TrainParams* p, bool see_lock = true);
// The first field in which the configuration file `config` differs from `p`, as
// "training.steps_per_episode is 3000 there, 5000 here"; "" when they are the same.
std::string config_difference(const std::filesystem::path& config, const TrainParams& p);

// How a command means to write a run folder.
enum class RunUse {
  start,      // `train`: a new run (fresh or unstarted)
  resume,     // `train --resume`: a run with a checkpoint
  carry_on,   // `sweep`, `reproduce`: start, resume, or nothing to do when complete
};

// Thrown when another process holds the folder: "--out: DIR is busy: process N writes it".
class RunBusy : public InputError {
 public:
  RunBusy(const std::string& message, long holder) : InputError(message), holder_(holder) {}
  long holder() const { return holder_; }

 private:
  long holder_;
};

// A run folder held for writing: its lock is held while this object (or a copy) lives.
class HeldRun {
 public:
  // Takes `dir` for `use`: decides its state under its lock (making the folder and the lock file
  // when it is fresh) and refuses, with InputError naming `option`, every state that `use` does
  // not take, before it writes anything. A folder another process holds throws RunBusy, or with
  // `wait` is waited for. A fresh or unstarted folder is given its marker, INCOMPLETE and
  // config.toml; `p` is the configuration (null for resume: the folder's own; given, a folder of
  // another configuration is refused). Refusals say what to do in the words of `audience`.
  static HeldRun hold(const std::filesystem::path& dir, const TrainParams* p, RunUse use, const std::string& option,
                      bool wait = false, Audience audience = Audience::cli);

  // The state the folder was in when it was taken: fresh, unstarted, resumable or complete.
  RunState state() const { return state_; }
  const RunFolder& folder() const { return *folder_; }
  // A new trainer, or for a resumable run the one of its checkpoint (FileError when damaged).
  std::unique_ptr<Trainer> trainer() const;
  // Removes what this command wrote into a run it started: the folders hold() made, else the
  // run's own files. Never anything else.
  void discard() const;

 private:
  HeldRun() = default;
  // Removes the run's own entries of the folder (is_run_entry), the lock file with `lock_too`.
  void remove_run_files(bool lock_too) const;
  std::filesystem::path dir_;
  RunState state_ = RunState::fresh;
  std::optional<RunFolder> folder_;
  std::shared_ptr<FileLock> lock_;
  std::filesystem::path made_;  // the topmost folder hold() made, empty when none
};

}  // namespace crawlerlab
