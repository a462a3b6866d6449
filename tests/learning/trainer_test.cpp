// The training protocol end to end, in memory: hive learns the paper's pi_H, two control
// centres beat it, distributed agents freeze. (Run folders and resuming: tests/store.)
#include <gtest/gtest.h>

#include "tests/learning/short_protocol.h"

#include <climits>
#include <filesystem>
#include <string>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/binary.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/trainer.h"

namespace crawlerlab {
namespace {

// reference-hive at Ns = 12, 1000 + 20000 steps (MODEL.md section 4).
constexpr double kReferenceHive12 = 0.01579067440;

// Advances the trainer to its end; returns the episodes played.
int run_to_end(Trainer& t) {
  int episodes = 0;
  while (!t.done()) {
    t.advance();
    ++episodes;
  }
  return episodes;
}

TrainParams paper_params(ArchKind kind, int suckers, int centers, std::uint64_t seed) {
  TrainParams p;
  p.arch = kind;
  p.centers = centers;
  p.crawler.suckers = suckers;
  p.seed = seed;
  return resolve(p);
}

TEST(Trainer, HiveLearnsPiHAsItsMostFrequentPolicyForMostSeeds) {
  // The paper's full protocol (6000 steps per episode, plateau, retries, 500 exploration episodes).
  int learned = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    Trainer t(paper_params(ArchKind::hive, 12, 0, seed));
    run_to_end(t);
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
  }
  EXPECT_GE(learned, 2) << "pi_H was the most frequent policy for " << learned << " of 3 seeds";
}

TEST(Trainer, TwoControlCentresBeatReferenceHive) {
  Trainer t(paper_params(ArchKind::cc, 12, 2, 1));
  run_to_end(t);
  const StoredPolicy& best = t.policies().policies()[static_cast<size_t>(t.policies().best())];
  EXPECT_GT(best.velocity, kReferenceHive12);
}

TrainParams short_params(ArchKind kind, int suckers, int centers) {
  return testing::short_protocol(kind, suckers, centers);
}

TEST(Trainer, DistributedFreezesConvergedAgents) {
  Trainer t(short_params(ArchKind::distributed, 5, 0));
  int max_frozen = 0;
  while (!t.done()) {
    const EpisodeReport r = t.advance();
    if (r.row->phase == TrainPhase::training) max_frozen = std::max(max_frozen, r.frozen_tables);
  }
  if (t.converged_episode() > 0) {
    EXPECT_EQ(max_frozen, 5);  // all frozen on the converged episode
  }
  EXPECT_GT(max_frozen, 0);
}

TEST(Trainer, AdvancesOneEpisodeAtATimeAndReportsTheEnd) {
  const TrainParams p = short_params(ArchKind::hive, 5, 0);
  Trainer t(p);
  int episodes = 0, finished = 0;
  while (!t.done()) {
    const EpisodeReport r = t.advance();
    ASSERT_NE(r.row, nullptr);
    EXPECT_EQ(r.row, &t.curve().back());
    EXPECT_EQ(static_cast<int>(t.curve().size()), ++episodes);
    finished += r.finished;
  }
  EXPECT_EQ(finished, 1);
  EXPECT_EQ(t.phase(), TrainPhase::done);
  EXPECT_EQ(t.policies().total(), p.exploration_episodes + 1);
  EXPECT_GT(t.policies().policies()[0].velocity, 0.0) << "policies are evaluated at the end";
  const EpisodeReport after = t.advance();  // done: nothing more happens
  EXPECT_EQ(after.row, nullptr);
  EXPECT_EQ(static_cast<int>(t.curve().size()), episodes);
}

// A checkpoint's steps per episode is what its attempt gives: a corrupt LLONG_MAX is refused,
// where it used to load and overflow (undefined) on the next retry's added steps.
TEST(Trainer, LoadRefusesStepsPerEpisodeItsAttemptCannotHave) {
  const TrainParams p = short_params(ArchKind::hive, 5, 0);
  Trainer t(p);
  t.advance();
  BinaryWriter w;
  const auto tables = t.save(w);
  std::string bytes = w.bytes();
  for (const auto& q : tables) bytes.append(reinterpret_cast<const char*>(q.data()), q.size() * sizeof(double));
  const auto path = std::filesystem::temp_directory_path() / ("crawlerlab_trainer_test_" + std::to_string(::getpid()));
  write_file_atomic(path, bytes);
  {
    Trainer back(p);
    BinaryReader r(path);
    EXPECT_NO_THROW(back.load(r)) << "the checkpoint as saved loads";
  }
  // save() writes phase, attempt, episode and converged episode (ints), then steps per episode.
  const long long huge = LLONG_MAX;
  bytes.replace(4 * sizeof(int), sizeof huge, reinterpret_cast<const char*>(&huge), sizeof huge);
  write_file_atomic(path, bytes);
  Trainer back(p);
  BinaryReader r(path);
  EXPECT_THROW(back.load(r), FileError);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace crawlerlab
