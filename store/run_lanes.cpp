// train_runs (store/run_folder.h): the runs of a process trained to their ends, those of one
// point in lanes. Each run keeps its own session clock, checkpoint times and results, as
// RunFolder::train gives one run; lanes only change who plays the steps.
#include <algorithm>
#include <memory>

#include "io/clock.h"
#include "learning/trainer_lanes.h"
#include "store/run_folder.h"

namespace crawlerlab {

namespace {

// A run's session: when it started, its steps then, and when its next checkpoint is due.
struct Session {
  double start = 0, next_checkpoint = 0;
  long long steps0 = 0;
  // Checkpointed as it waits to explore: its state does not change while it waits, so the
  // checkpoint stays its state until it plays again.
  bool saved_waiting = false;
};

// Lanes and the jobs in them, lane by lane.
struct LaneGroup {
  std::unique_ptr<TrainerLanes> lanes;
  std::vector<int> jobs;
  double next_checkpoint = 0;
  // Too few runs left to be worth lanes: at the next re-synchronisation they go on alone.
  bool dissolving = false;
};

}  // namespace

bool train_runs(std::vector<RunJob>& jobs, int lanes, const RunsHooks& hooks) {
  const int n = static_cast<int>(jobs.size());
  std::vector<Session> session(static_cast<size_t>(n));
  std::vector<char> running(static_cast<size_t>(n), 1), in_lanes(static_cast<size_t>(n), 0);
  bool stop_requested = false;  // latched, as RunFolder::train's
  const auto stopping = [&] { return stop_requested = stop_requested || (hooks.should_stop && hooks.should_stop()); };
  const auto first_checkpoint = [&](int j) {
    return now_seconds() + std::min(RunFolder::kFirstCheckpointSeconds, jobs[static_cast<size_t>(j)].folder->params().checkpoint_seconds);
  };
  for (int j = 0; j < n; ++j) {
    session[static_cast<size_t>(j)] = {now_seconds(), first_checkpoint(j), jobs[static_cast<size_t>(j)].trainer->learning_steps()};
    jobs[static_cast<size_t>(j)].status = TrainStatus::interrupted;
  }
  // Of `candidates`, the runs that can share lanes, up to `lanes` a group, each group led by
  // its first run.
  std::vector<LaneGroup> groups;
  const auto form_groups = [&](const std::vector<int>& candidates) {
    for (size_t i = 0; i < candidates.size() && lanes > 1; ++i) {
      const int j = candidates[i];
      Trainer& t = *jobs[static_cast<size_t>(j)].trainer;
      if (in_lanes[static_cast<size_t>(j)] || t.done() || !TrainerLanes::can_enter(t)) continue;
      std::vector<int> members{j};
      for (size_t c = i + 1; c < candidates.size() && static_cast<int>(members.size()) < std::min(lanes, CrawlerLanes::kLanes); ++c) {
        const int k = candidates[c];
        if (!in_lanes[static_cast<size_t>(k)] && TrainerLanes::can_share(t, *jobs[static_cast<size_t>(k)].trainer))
          members.push_back(k);
      }
      if (static_cast<int>(members.size()) < std::max(2, TrainerLanes::members_worth_lanes(t.params().spec()))) continue;
      std::vector<Trainer*> trainers;
      for (int k : members) trainers.push_back(jobs[static_cast<size_t>(k)].trainer), in_lanes[static_cast<size_t>(k)] = 1;
      groups.push_back({std::make_unique<TrainerLanes>(trainers), members, first_checkpoint(j)});
    }
  };
  {
    std::vector<int> all(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) all[static_cast<size_t>(j)] = j;
    form_groups(all);
  }

  const auto checkpoint = [&](int j) {
    jobs[static_cast<size_t>(j)].folder->write_checkpoint(*jobs[static_cast<size_t>(j)].trainer);
    session[static_cast<size_t>(j)].next_checkpoint =
        now_seconds() + jobs[static_cast<size_t>(j)].folder->params().checkpoint_seconds;
  };
  const auto report = [&](int j, const EpisodeReport& r, int together = 1) {
    if (!hooks.on_episode) return;
    const Trainer& t = *jobs[static_cast<size_t>(j)].trainer;
    const Session& s = session[static_cast<size_t>(j)];
    const double now = now_seconds();
    EpisodeInfo info;
    info.report = &r;
    info.lanes = together;
    info.steps_per_second = now > s.start ? static_cast<double>(t.learning_steps() - s.steps0) / (now - s.start) : 0.0;
    info.eta_seconds = info.steps_per_second > 0 ? t.steps_left_at_best() / info.steps_per_second : 0.0;
    hooks.on_episode(j, info);
  };
  const auto fail = [&](int j) {
    jobs[static_cast<size_t>(j)].error = std::current_exception();
    running[static_cast<size_t>(j)] = 0;
  };

  while (std::any_of(running.begin(), running.end(), [](char r) { return r != 0; })) {
    for (auto g = groups.begin(); g != groups.end();) {
      const auto pause = [&] { return g->dissolving || stopping() || now_seconds() >= g->next_checkpoint; };
      const auto leave = [&] {  // every run of the group goes on alone
        for (int j : g->jobs) in_lanes[static_cast<size_t>(j)] = 0;
        return groups.erase(g);
      };
      // The lanes' runs, all at one step: checkpointed together, and with a stop they end here.
      const auto checkpoint_all = [&] {
        for (int j : g->jobs) checkpoint(j);
        g->next_checkpoint = now_seconds() + jobs[static_cast<size_t>(g->jobs.front())].folder->params().checkpoint_seconds;
        if (!stopping()) return false;
        for (int j : g->jobs) running[static_cast<size_t>(j)] = 0;
        return true;
      };
      std::vector<EpisodeReport> reports;
      try {
        reports = g->lanes->advance(pause);
      } catch (...) {
        // Which lane threw is not known: each run starts again alone from its last checkpoint
        // (or its start), and one that throws again fails alone.
        for (int j : g->jobs) {
          RunJob& job = jobs[static_cast<size_t>(j)];
          try {
            job.replaced = job.folder->has_checkpoint() ? job.folder->resume() : std::make_unique<Trainer>(job.folder->params());
            job.trainer = job.replaced.get();
          } catch (...) {
            fail(j);
          }
        }
        g = leave();
        continue;
      }
      // On a re-synchronisation of the CPG: a due checkpoint (or a stop) of every member, then
      // the lanes' end if too few are left; true when the group is gone (g moved past it).
      const auto at_resync = [&] {
        if (stopping() || now_seconds() >= g->next_checkpoint) {
          g->lanes->sync();  // the states into the trainers, for their checkpoints
          if (checkpoint_all()) {
            g = groups.erase(g);
            return true;
          }
        }
        if (!g->dissolving) return false;
        g->lanes->release();
        g = leave();
        return true;
      };
      if (reports.front().paused) {
        if (!at_resync()) ++g;
        continue;
      }
      const std::vector<int> members = g->jobs;
      for (size_t i = 0; i < members.size(); ++i) report(members[i], reports[i], static_cast<int>(members.size()));
      // Those whose phase ended go on alone, or wait to explore in lanes again.
      g->jobs.clear();
      for (int j : members) {
        const Trainer* t = jobs[static_cast<size_t>(j)].trainer;
        if (std::find(g->lanes->members().begin(), g->lanes->members().end(), t) != g->lanes->members().end())
          g->jobs.push_back(j);
        else
          in_lanes[static_cast<size_t>(j)] = 0;
      }
      if (g->jobs.empty()) {
        g = groups.erase(g);
        continue;
      }
      const ArchSpec spec = jobs[static_cast<size_t>(g->jobs.front())].trainer->params().spec();
      g->dissolving = static_cast<int>(g->jobs.size()) < TrainerLanes::members_worth_lanes(spec);
      // An episode's end can fall on a re-synchronisation too.
      if (g->lanes->checkpointable() && at_resync()) continue;
      ++g;
    }

    // A run at the start of its exploration waits there while a run that may join it is still
    // training (on one core the wait costs nothing: the others' steps fill it); once none is,
    // the runs waiting explore together in lanes, those too few for lanes alone.
    std::vector<char> waiting(static_cast<size_t>(n), 0);
    if (lanes > 1) {
      std::vector<int> ready;
      for (int j = 0; j < n; ++j) {
        if (!running[static_cast<size_t>(j)] || in_lanes[static_cast<size_t>(j)]) continue;
        const Trainer& t = *jobs[static_cast<size_t>(j)].trainer;
        if (!TrainerLanes::waits_to_explore(t)) continue;
        bool wait = false;
        for (int k = 0; k < n && !wait; ++k)
          wait = k != j && running[static_cast<size_t>(k)] &&
                 TrainerLanes::may_explore_with(t, *jobs[static_cast<size_t>(k)].trainer);
        if (wait) waiting[static_cast<size_t>(j)] = 1;
        else ready.push_back(j);
      }
      if (ready.size() > 1) form_groups(ready);
    }

    // Every run not in lanes plays one episode (or what a pause leaves of it) alone.
    for (int j = 0; j < n; ++j) {
      if (!running[static_cast<size_t>(j)] || in_lanes[static_cast<size_t>(j)]) continue;
      RunJob& job = jobs[static_cast<size_t>(j)];
      Session& s = session[static_cast<size_t>(j)];
      Trainer& t = *job.trainer;
      if (waiting[static_cast<size_t>(j)]) {
        // On a re-synchronisation of the CPG (the crawler's restart): checkpointed once, when
        // its checkpoint falls due or a stop comes, whichever is first.
        try {
          const bool stop = stopping();
          if (!s.saved_waiting && (stop || now_seconds() >= s.next_checkpoint)) {
            checkpoint(j);
            s.saved_waiting = true;
          }
          if (stop) running[static_cast<size_t>(j)] = 0;
        } catch (...) {
          fail(j);
        }
        continue;
      }
      try {
        if (t.done()) {
          job.folder->complete_run(t, now_seconds() - s.start);
          job.status = TrainStatus::done;
          running[static_cast<size_t>(j)] = 0;
          continue;
        }
        const EpisodeReport r = t.advance([&] { return stopping() || now_seconds() >= s.next_checkpoint; });
        if (r.paused) {
          checkpoint(j);
          if (stopping()) running[static_cast<size_t>(j)] = 0;
          continue;
        }
        report(j, r);
        if (t.done() || !t.checkpointable()) continue;
        const bool stop = stopping();
        if (stop || now_seconds() >= s.next_checkpoint) checkpoint(j);
        if (stop) running[static_cast<size_t>(j)] = 0;
      } catch (...) {
        fail(j);
      }
    }
  }
  return !stop_requested;
}

}  // namespace crawlerlab
