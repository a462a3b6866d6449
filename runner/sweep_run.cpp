#include "runner/sweep_run.h"

#include <exception>
#include <memory>
#include <optional>

#include <map>

#include "io/peak_memory.h"
#include "learning/trainer_lanes.h"
#include "store/config_toml.h"
#include "store/run_folder.h"
#include "store/sweep.h"

namespace crawlerlab {

RunOutcome execute_sweep_run(const std::filesystem::path& dir, const SweepRun& r, bool wait_for_lock,
                             const std::function<bool()>& should_stop) {
  return execute_sweep_runs(dir, {&r}, wait_for_lock, should_stop, 1).front();
}

std::vector<RunOutcome> execute_sweep_runs(const std::filesystem::path& dir, const std::vector<const SweepRun*>& runs,
                                           bool wait_for_lock, const std::function<bool()>& should_stop, int lanes) {
  std::vector<RunOutcome> out(runs.size());
  const auto failed = [&](size_t i, const std::string& error) {
    try {
      record_run_failed(dir, *runs[i], error);
    } catch (const std::exception&) {
    }
    out[i] = {RunOutcome::Result::failed, error};
  };
  // Each run taken under its lock; those to train, with their trainers, in `jobs`.
  std::vector<std::optional<HeldRun>> held(runs.size());
  std::vector<std::unique_ptr<Trainer>> trainers;
  std::vector<RunJob> jobs;
  std::vector<size_t> job_run;
  for (size_t i = 0; i < runs.size(); ++i) {
    const SweepRun& r = *runs[i];
    try {
      if (!r.error.empty()) {
        failed(i, r.error);
        continue;
      }
      try {
        held[i] = HeldRun::hold(sweep_run_dir(dir, r), &r.params, RunUse::carry_on, "sweep", wait_for_lock);
      } catch (const RunBusy&) {
        out[i] = {RunOutcome::Result::busy, ""};
        continue;
      }
      remove_status_temporaries(dir, r);
      if (held[i]->state() == RunState::complete) {
        record_run_complete(dir, r);
        out[i] = {RunOutcome::Result::complete, ""};
        continue;
      }
      // A damaged checkpoint (checkpoints are renamed into place whole, so not a kill) fails
      // the run and is kept for its owner to look at; it is never deleted here.
      trainers.push_back(held[i]->trainer());
      RunJob job;
      job.folder = &held[i]->folder();
      job.trainer = trainers.back().get();
      jobs.push_back(std::move(job));
      job_run.push_back(i);
    } catch (const std::exception& e) {
      failed(i, e.what());
    }
  }
  if (jobs.empty()) return out;
  // A forked child starts with its parent's peak and an MPI rank trains run after run: each
  // process's runs report their own.
  reset_peak_memory();
  RunsHooks hooks;
  hooks.should_stop = should_stop;
  train_runs(jobs, lanes, hooks);
  for (size_t k = 0; k < jobs.size(); ++k) {
    const size_t i = job_run[k];
    if (jobs[k].error) {
      // A run that saved nothing (a full disk, an unstable crawler) leaves nothing behind.
      try {
        if (held[i]->state() != RunState::resumable && !held[i]->folder().has_checkpoint()) held[i]->discard();
        std::rethrow_exception(jobs[k].error);
      } catch (const std::exception& e) {
        failed(i, e.what());
      }
      continue;
    }
    if (jobs[k].status == TrainStatus::interrupted) {
      out[i] = {RunOutcome::Result::interrupted, ""};
      continue;
    }
    try {
      record_run_trained(dir, *runs[i], peak_memory_bytes());
      out[i] = {RunOutcome::Result::trained, ""};
    } catch (const std::exception& e) {
      failed(i, e.what());
    }
  }
  return out;
}

std::vector<std::vector<int>> lane_batches(const SweepGrid& g, const std::vector<int>& order, int lanes, int workers) {
  // A run's configuration without its seed: the runs that may share lanes have the same.
  const auto key = [&](const SweepRun& r) {
    TrainParams p = r.params;
    p.seed = 0;
    return toml_text(train_config_document(p));
  };
  const auto capable = [&](const SweepRun& r) {
    return lanes > 1 && r.error.empty() && TrainerLanes::members_worth_lanes(r.params.spec()) <= lanes;
  };
  // The lane-capable runs of each configuration, cut into batches of up to `lanes`.
  std::map<std::string, std::vector<std::vector<int>>> by_key;
  for (int r : order) {
    const SweepRun& run = g.runs[static_cast<size_t>(r)];
    if (!capable(run)) continue;
    auto& batches = by_key[key(run)];
    if (batches.empty() || static_cast<int>(batches.back().size()) >= lanes) batches.push_back({});
    batches.back().push_back(r);
  }
  // Each batch where its first run stands in `order`; one too small to be worth lanes run by
  // run. With `keyed` false, batches of keyed tables too.
  const auto cut = [&](bool keyed) {
    std::map<int, const std::vector<int>*> batch_of;  // a batch's first run -> the batch
    std::map<int, bool> in_batch;
    for (const auto& [id, batches] : by_key)
      for (const auto& b : batches) {
        const ArchSpec spec = g.runs[static_cast<size_t>(b.front())].params.spec();
        if (static_cast<int>(b.size()) < TrainerLanes::members_worth_lanes(spec) || (!keyed && !one_sucker_agents(spec)))
          continue;
        batch_of[b.front()] = &b;
        for (int r : b) in_batch[r] = true;
      }
    std::vector<std::vector<int>> out;
    for (int r : order) {
      if (const auto b = batch_of.find(r); b != batch_of.end()) out.push_back(*b->second);
      else if (!in_batch.count(r)) out.push_back({r});
    }
    return out;
  };
  // Keyed tables learn lane by lane, only the physics is shared: eight lanes save a quarter of
  // their runs' time on one core, where alone they would train on every worker at once. So
  // they share lanes only where the batches are enough to keep the workers busy.
  std::vector<std::vector<int>> out = cut(true);
  if (workers > 1 && static_cast<int>(out.size()) < 2 * workers) out = cut(false);
  return out;
}

}  // namespace crawlerlab
