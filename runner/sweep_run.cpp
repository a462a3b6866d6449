#include "runner/sweep_run.h"

#include <memory>
#include <optional>

#include "io/peak_memory.h"
#include "store/run_folder.h"
#include "store/sweep.h"

namespace crawlerlab {

RunOutcome execute_sweep_run(const std::filesystem::path& dir, const SweepRun& r, bool wait_for_lock,
                             const std::function<bool()>& should_stop) {
  try {
    if (!r.error.empty()) {
      record_run_failed(dir, r, r.error);
      return {RunOutcome::Result::failed, r.error};
    }
    const std::filesystem::path d = sweep_run_dir(dir, r);
    std::optional<HeldRun> held;
    try {
      held = HeldRun::hold(d, &r.params, RunUse::carry_on, "sweep", wait_for_lock);
    } catch (const RunBusy&) {
      return {RunOutcome::Result::busy, ""};
    }
    remove_status_temporaries(dir, r);
    if (held->state() == RunState::complete) {
      record_run_complete(dir, r);
      return {RunOutcome::Result::complete, ""};
    }
    // A damaged checkpoint (checkpoints are renamed into place whole, so not a kill) fails
    // the run and is kept for its owner to look at; it is never deleted here.
    std::unique_ptr<Trainer> trainer = held->trainer();
    // A forked child starts with its parent's peak and an MPI rank trains run after run: each
    // run reports its own.
    reset_peak_memory();
    TrainHooks hooks;
    hooks.should_stop = should_stop;
    try {
      if (held->folder().train(*trainer, hooks) == TrainStatus::interrupted) return {RunOutcome::Result::interrupted, ""};
    } catch (...) {
      // A run that saved nothing (a full disk, an unstable crawler) leaves nothing behind.
      if (held->state() != RunState::resumable && !held->folder().has_checkpoint()) held->discard();
      throw;
    }
    record_run_trained(dir, r, peak_memory_bytes());
    return {RunOutcome::Result::trained, ""};
  } catch (const std::exception& e) {
    try {
      record_run_failed(dir, r, e.what());
    } catch (const std::exception&) {
    }
    return {RunOutcome::Result::failed, e.what()};
  }
}

}  // namespace crawlerlab
