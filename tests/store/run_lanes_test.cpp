// train_runs (store/run_folder.h) when its lanes throw: every run of the lanes starts again
// alone from its own last checkpoint and ends with the files it gives trained alone from the
// start; none of them fails or loses a file.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/atomic_file.h"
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

}  // namespace
}  // namespace crawlerlab
