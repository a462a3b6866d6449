// The training protocol end to end: hive learns the paper's pi_H, two control centres beat it,
// and a run interrupted and resumed writes the same files as one that was not.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>

#include "io/atomic_file.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/trainer.h"

namespace crawlerlab {
namespace {

namespace fs = std::filesystem;

// reference-hive at Ns = 12, 1000 + 20000 steps (MODEL.md section 4).
constexpr double kReferenceHive12 = 0.01579067440;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("crawlerlab_trainer_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TrainParams paper_params(ArchKind kind, int suckers, int centers, std::uint64_t seed) {
  TrainParams p;
  p.arch = {kind, suckers, centers};
  p.crawler.suckers = suckers;
  p.seed = seed;
  return resolve(p);
}

TEST(Trainer, HiveLearnsPiHAsItsMostFrequentPolicyForMostSeeds) {
  // The paper's full protocol (6000 steps per episode, plateau, retries, 500 exploration episodes).
  int learned = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const fs::path dir = fresh_dir("hive" + std::to_string(seed));
    Trainer t(paper_params(ArchKind::hive, 12, 0, seed), dir);
    ASSERT_EQ(t.run(), TrainStatus::done);
    EXPECT_GT(t.converged_episode(), 0) << "seed " << seed;
    EXPECT_EQ(t.policies().total(), 501);
    const StoredPolicy& top = t.policies().policies()[static_cast<size_t>(t.policies().most_frequent())];
    std::vector<std::uint32_t> pi_h(kNamedStates);
    for (int s = 0; s < kNamedStates; ++s) pi_h[static_cast<size_t>(s)] = reference_hive_actions()[static_cast<size_t>(s)];
    if (top.policy.actions[0] == pi_h) {
      ++learned;
      // The same actions give the same trajectory: the velocity is reference-hive's to the bit.
      CrawlerParams cp;
      auto ref = make_fixed_policy("reference-hive", cp);
      EXPECT_EQ(top.velocity, evaluate(cp, *ref).velocity);
      EXPECT_NEAR(top.velocity, kReferenceHive12, 5e-12);
    }
    fs::remove_all(dir);
  }
  EXPECT_GE(learned, 2) << "pi_H was the most frequent policy for " << learned << " of 3 seeds";
}

TEST(Trainer, TwoControlCentresBeatReferenceHive) {
  const fs::path dir = fresh_dir("cc2");
  Trainer t(paper_params(ArchKind::cc, 12, 2, 1), dir);
  ASSERT_EQ(t.run(), TrainStatus::done);
  const StoredPolicy& best = t.policies().policies()[static_cast<size_t>(t.policies().best())];
  EXPECT_GT(best.velocity, kReferenceHive12);
  fs::remove_all(dir);
}

// A short protocol (same code paths, fewer and shorter episodes) for the resume test. Episode
// lengths are multiples of 256 so that every boundary can be checkpointed.
TrainParams short_params(ArchKind kind, int suckers, int centers) {
  TrainParams p;
  p.arch = {kind, suckers, centers};
  p.crawler.suckers = suckers;
  p.seed = 42;
  p.schedule_episodes = 60;
  p.max_episodes = 90;
  p.max_attempts = 2;
  p.plateau_start = 60;
  p.plateau_window = 15;
  p.steps_per_episode = 512;
  p.retry_extra_steps = 256;
  p.exploration_episodes = 40;
  p.exploration_steps = 512;
  p.eval_steps = 2000;
  p.best_count = 20;
  p.checkpoint_seconds = 1e9;  // only when asked to stop
  return resolve(p);
}

std::map<std::string, std::string> folder_files(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(dir)) files[e.path().filename().string()] = read_file(e.path());
  return files;
}

class Resume : public ::testing::TestWithParam<ArchSpec> {};

TEST_P(Resume, InterruptedTwiceAndResumedEqualsUninterrupted) {
  const ArchSpec a = GetParam();
  const TrainParams p = short_params(a.kind, a.suckers, a.centers);
  const std::string name(arch_name(a.kind));
  const fs::path whole = fresh_dir("whole_" + name), parts = fresh_dir("parts_" + name);
  ASSERT_EQ(Trainer(p, whole).run(), TrainStatus::done);

  // Stop once in training and once in exploration.
  int boundaries = 0;
  TrainHooks hooks;
  hooks.should_stop = [&] { return ++boundaries == 30 || boundaries == 100; };
  ASSERT_EQ(Trainer(p, parts).run(hooks), TrainStatus::interrupted);
  ASSERT_TRUE(fs::exists(parts / "checkpoint.bin"));
  ASSERT_TRUE(fs::exists(parts / "learning_curve.csv"));
  auto second = Trainer::resume(p, parts);
  ASSERT_EQ(second->run(hooks), TrainStatus::interrupted);
  ASSERT_EQ(second->phase(), TrainPhase::exploration);
  auto third = Trainer::resume(p, parts);
  ASSERT_EQ(third->run(hooks), TrainStatus::done);

  EXPECT_FALSE(fs::exists(parts / "checkpoint.bin"));
  const auto w = folder_files(whole), r = folder_files(parts);
  ASSERT_EQ(w.size(), r.size());
  for (const auto& [file, bytes] : w) {
    ASSERT_TRUE(r.count(file)) << file;
    EXPECT_TRUE(r.at(file) == bytes) << file << " differs after resume";
  }
  fs::remove_all(whole);
  fs::remove_all(parts);
}

INSTANTIATE_TEST_SUITE_P(Architectures, Resume,
                         ::testing::Values(ArchSpec{ArchKind::hive, 5, 0}, ArchSpec{ArchKind::distributed, 5, 0},
                                           ArchSpec{ArchKind::cc, 6, 2}),
                         [](const auto& info) { return std::string(info.param.kind == ArchKind::hive ? "hive"
                                                                   : info.param.kind == ArchKind::cc ? "cc"
                                                                                                     : "distributed"); });

TEST(Trainer, ResumeRefusesOtherParameters) {
  TrainParams p = short_params(ArchKind::hive, 5, 0);
  const fs::path dir = fresh_dir("other");
  TrainHooks hooks;
  hooks.should_stop = [] { return true; };
  ASSERT_EQ(Trainer(p, dir).run(hooks), TrainStatus::interrupted);
  p.seed = 43;
  EXPECT_THROW(Trainer::resume(p, dir), FileError);
  fs::remove_all(dir);
}

TEST(Trainer, DistributedFreezesConvergedAgents) {
  TrainParams p = short_params(ArchKind::distributed, 5, 0);
  const fs::path dir = fresh_dir("freeze");
  Trainer t(p, dir);
  int max_frozen = 0;
  TrainHooks hooks;
  hooks.on_episode = [&](const EpisodeInfo& info) {
    if (info.row->phase == TrainPhase::training) max_frozen = std::max(max_frozen, info.frozen_tables);
  };
  ASSERT_EQ(t.run(hooks), TrainStatus::done);
  if (t.converged_episode() > 0) {
    EXPECT_EQ(max_frozen, 5);  // all frozen on the converged episode
  }
  EXPECT_GT(max_frozen, 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crawlerlab
