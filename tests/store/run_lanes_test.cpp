// train_runs (store/run_folder.h) when its lanes throw: every run of the lanes starts again
// alone from its own last checkpoint and ends with the files it gives trained alone from the
// start; none of them fails or loses a file. And runs that end training apart explore
// together, with the files each gives alone, each checkpointed once while it waits for the others.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.h"
#include "learning/trainer_lanes.h"
#include "store/run_folder.h"
#include "tests/learning/short_protocol.h"

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;

constexpr int kRuns = 8;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("crawlerlab_run_lanes_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

// Hive runs whose episodes are longer than the chunks lanes pause between, so that a pause,
// and the stop hook it polls, falls inside an episode played in lanes.
TrainParams params(int run) {
  TrainParams p = testing::short_protocol(ArchKind::hive, 7, 0);
  testing::long_episodes(p);
  p.exploration_episodes = 6;
  p.seed = 200 + static_cast<std::uint64_t>(run);
  return resolve(p);
}

// Every file of the folder but summary.json, whose wall times differ from run to run.
std::map<std::string, std::string> folder_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename() != "summary.json") files[e.path().filename().string()] = read_file(e.path());
  return files;
}

TEST(TrainRuns, LanesThatThrowRestartEachRunAloneFromItsCheckpoint) {
  const fs::path root = fresh_dir("throw");
  std::vector<RunFolder> alone, lanes;
  for (int r = 0; r < kRuns; ++r) {
    alone.push_back(RunFolder::create(root / "alone" / std::to_string(r), params(r)));
    lanes.push_back(RunFolder::create(root / "lanes" / std::to_string(r), params(r)));
  }
  for (const RunFolder& f : alone) {
    Trainer t(f.params());
    ASSERT_EQ(f.train(t), TrainStatus::done);
  }

  // Each run alone to its first pause, where a stop checkpoints it: all at one step.
  {
    std::vector<std::unique_ptr<Trainer>> trainers;
    std::vector<RunJob> jobs(kRuns);
    for (int r = 0; r < kRuns; ++r) {
      trainers.push_back(std::make_unique<Trainer>(lanes[static_cast<size_t>(r)].params()));
      jobs[static_cast<size_t>(r)].folder = &lanes[static_cast<size_t>(r)];
      jobs[static_cast<size_t>(r)].trainer = trainers.back().get();
    }
    RunsHooks stop;
    stop.should_stop = [] { return true; };
    ASSERT_FALSE(train_runs(jobs, 1, stop));
    for (const RunFolder& f : lanes) ASSERT_TRUE(f.has_checkpoint());
  }

  // Resumed into lanes, whose first pause throws (the stop hook, polled there, is the one
  // thing a test can make throw inside the lanes' steps): each run starts again alone from its
  // checkpoint.
  std::vector<std::unique_ptr<Trainer>> trainers;
  std::vector<RunJob> jobs(kRuns);
  for (int r = 0; r < kRuns; ++r) {
    trainers.push_back(lanes[static_cast<size_t>(r)].resume());
    jobs[static_cast<size_t>(r)].folder = &lanes[static_cast<size_t>(r)];
    jobs[static_cast<size_t>(r)].trainer = trainers.back().get();
  }
  int polls = 0;
  RunsHooks hooks;
  hooks.should_stop = [&polls]() -> bool {
    if (++polls == 1) throw std::runtime_error("a lane failed");
    return false;
  };
  ASSERT_TRUE(train_runs(jobs, kRuns, hooks));
  EXPECT_GT(polls, 1);
  for (int r = 0; r < kRuns; ++r) {
    SCOPED_TRACE("run " + std::to_string(r));
    const RunJob& job = jobs[static_cast<size_t>(r)];
    EXPECT_FALSE(job.error) << "the run failed";
    EXPECT_EQ(job.status, TrainStatus::done);
    ASSERT_NE(job.replaced, nullptr) << "the run did not start again from its checkpoint";
    EXPECT_EQ(job.trainer, job.replaced.get());
    EXPECT_EQ(folder_files(lanes[static_cast<size_t>(r)].dir()), folder_files(alone[static_cast<size_t>(r)].dir()));
  }
  if (!HasFailure()) fs::remove_all(root);
}

// Hive runs that end training at different episodes (the plateau of
// tests/learning/trainer_lanes_test.cpp), with a few exploration episodes.
TrainParams staggered(int run) {
  TrainParams p = testing::short_protocol(ArchKind::hive, 7, 0);
  p.steps_per_episode = 600;
  p.retry_extra_steps = 300;
  p.plateau.start = 40;
  p.plateau.window = 10;
  p.plateau.threshold = 0.05;
  p.exploration_episodes = 6;
  p.seed = 100 + static_cast<std::uint64_t>(run);
  return resolve(p);
}

// An episode as reported: its phase and how many runs played it together.
struct Played {
  TrainPhase phase;
  int lanes;
};

// Trains kRuns staggered runs with `lanes` and returns every episode reported, in order, after
// checking each run's files against `alone`.
std::vector<Played> train_staggered(const fs::path& root, int lanes, const std::vector<RunFolder>& alone) {
  std::vector<RunFolder> folders;
  std::vector<std::unique_ptr<Trainer>> trainers;
  std::vector<RunJob> jobs(kRuns);
  for (int r = 0; r < kRuns; ++r) {
    folders.push_back(RunFolder::create(root / std::to_string(r), staggered(r)));
    trainers.push_back(std::make_unique<Trainer>(folders.back().params()));
  }
  for (int r = 0; r < kRuns; ++r) {
    jobs[static_cast<size_t>(r)].folder = &folders[static_cast<size_t>(r)];
    jobs[static_cast<size_t>(r)].trainer = trainers[static_cast<size_t>(r)].get();
  }
  std::vector<Played> played;
  RunsHooks hooks;
  hooks.on_episode = [&](int, const EpisodeInfo& info) {
    if (info.report && info.report->row) played.push_back({info.report->row->phase, info.lanes});
  };
  EXPECT_TRUE(train_runs(jobs, lanes, hooks));
  for (int r = 0; r < kRuns; ++r) {
    SCOPED_TRACE("run " + std::to_string(r) + ", lanes " + std::to_string(lanes));
    EXPECT_EQ(jobs[static_cast<size_t>(r)].status, TrainStatus::done);
    EXPECT_EQ(folder_files(folders[static_cast<size_t>(r)].dir()), folder_files(alone[static_cast<size_t>(r)].dir()));
  }
  return played;
}

TEST(TrainRuns, RunsThatEndTrainingApartExploreTogetherInLanes) {
  const fs::path root = fresh_dir("explore");
  std::vector<RunFolder> alone;
  for (int r = 0; r < kRuns; ++r) {
    alone.push_back(RunFolder::create(root / "alone" / std::to_string(r), staggered(r)));
    Trainer t(alone.back().params());
    ASSERT_EQ(alone.back().train(t), TrainStatus::done);
  }
  const auto is = [](TrainPhase p) { return [p](const Played& e) { return e.phase == p; }; };
  const auto last_training = [&](const std::vector<Played>& ep) {
    return std::find_if(ep.rbegin(), ep.rend(), is(TrainPhase::training)).base() - ep.begin();
  };
  const auto first_exploration = [&](const std::vector<Played>& ep) {
    return std::find_if(ep.begin(), ep.end(), is(TrainPhase::exploration)) - ep.begin();
  };
  // One after another, a run explores as soon as its training ends: before others end theirs.
  const std::vector<Played> one = train_staggered(root / "one", 1, alone);
  EXPECT_LT(first_exploration(one), last_training(one));
  // In lanes, the runs wait at the start of exploration until every one has trained, then
  // explore together in eight lanes: the same files.
  const std::vector<Played> eight = train_staggered(root / "eight", kRuns, alone);
  ASSERT_EQ(eight.size(), one.size());
  EXPECT_GE(first_exploration(eight), last_training(eight));
  EXPECT_EQ(std::count_if(eight.begin(), eight.end(), is(TrainPhase::exploration)), kRuns * 6);
  for (const Played& e : eight) {
    if (e.phase == TrainPhase::exploration) {
      EXPECT_EQ(e.lanes, kRuns);
    }
  }
  if (!HasFailure()) fs::remove_all(root);
}

// A run waiting to explore does not change: it is checkpointed once there, not again every
// checkpoint period. With checkpoints due at every chance, each checkpoint seen while a run
// waits is taken away; one may be the end of its training's last episode, one its arrival.
TEST(TrainRuns, ARunWaitingToExploreIsCheckpointedOnce) {
  const fs::path root = fresh_dir("wait");
  std::vector<RunFolder> folders;
  std::vector<std::unique_ptr<Trainer>> trainers;
  std::vector<RunJob> jobs(kRuns);
  for (int r = 0; r < kRuns; ++r) {
    TrainParams p = staggered(r);
    p.checkpoint_seconds = 0;
    folders.push_back(RunFolder::create(root / std::to_string(r), p));
    trainers.push_back(std::make_unique<Trainer>(folders.back().params()));
  }
  for (int r = 0; r < kRuns; ++r) {
    jobs[static_cast<size_t>(r)].folder = &folders[static_cast<size_t>(r)];
    jobs[static_cast<size_t>(r)].trainer = trainers[static_cast<size_t>(r)].get();
  }
  std::vector<int> seen(kRuns, 0), waits(kRuns, 0);
  RunsHooks hooks;
  hooks.on_episode = [&](int, const EpisodeInfo&) {
    for (int r = 0; r < kRuns; ++r) {
      if (!TrainerLanes::waits_to_explore(*jobs[static_cast<size_t>(r)].trainer)) continue;
      ++waits[static_cast<size_t>(r)];
      const fs::path checkpoint = folders[static_cast<size_t>(r)].dir() / "checkpoint.bin";
      if (fs::exists(checkpoint)) ++seen[static_cast<size_t>(r)], fs::remove(checkpoint);
    }
  };
  ASSERT_TRUE(train_runs(jobs, kRuns, hooks));
  int waited_long = 0;
  for (int r = 0; r < kRuns; ++r) {
    SCOPED_TRACE("run " + std::to_string(r));
    EXPECT_EQ(jobs[static_cast<size_t>(r)].status, TrainStatus::done);
    EXPECT_LE(seen[static_cast<size_t>(r)], 2);
    waited_long += waits[static_cast<size_t>(r)] > 10;
  }
  EXPECT_GT(waited_long, 0) << "no run waited long enough to be checkpointed again";
  if (!HasFailure()) fs::remove_all(root);
}

}  // namespace
}  // namespace crawlerlab
