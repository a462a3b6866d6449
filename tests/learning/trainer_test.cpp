// The training protocol end to end, in memory: hive learns the paper's pi_H, two control
// centres beat it, distributed agents freeze. (Run folders and resuming: tests/store.)
#include <gtest/gtest.h>

#include "tests/learning/short_protocol.h"
#include "tests/learning/trainer_reload.h"

#include <climits>
#include <cmath>
#include <filesystem>
#include <string>
#include <sys/resource.h>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/binary.h"
#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/plateau.h"
#include "learning/trainer.h"

#include <algorithm>

namespace crawlerlab {
namespace {

// reference-hive at Ns = 12, 1000 + 20000 steps (docs/model.md, "Fixed policies").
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

TEST(Trainer, DistributedFrozenAgentPlaysOneEpisodeGreedilyThenAtTheFloorEpsilon) {
  const TrainParams p = short_params(ArchKind::distributed, 5, 0);
  Trainer t(p);
  std::vector<int> frozen_for(5, 0);  // episodes each table has been frozen, this attempt
  int checked = 0, attempt = 1;
  while (!t.done() && t.phase() == TrainPhase::training) {
    t.advance();
    if (t.phase() != TrainPhase::training) break;  // exploration unfreezes every agent
    if (t.attempts() != attempt) {
      attempt = t.attempts();
      std::fill(frozen_for.begin(), frozen_for.end(), 0);
    }
    for (int k = 0; k < 5; ++k) {
      if (!t.learner().frozen(k)) {
        EXPECT_EQ(frozen_for[static_cast<size_t>(k)], 0) << "an agent stays frozen for the rest of its attempt";
        continue;
      }
      // Greedy for the episode after its test passed, then the floor of the schedule.
      const double expected = frozen_for[static_cast<size_t>(k)]++ == 0 ? 0.0 : p.schedule.epsilon_end;
      EXPECT_EQ(t.learner().frozen_epsilon(k), expected) << "table " << k << " episode " << t.curve().back().episode;
      ++checked;
    }
  }
  EXPECT_GT(checked, 5) << "some agent froze and played on frozen";
}

TEST(Trainer, DistributedEndsOnlyWhenEveryAgentPassesInTheSameEpisode) {
  // An early, finely rounded plateau test during the schedule: an agent frozen early can fail
  // its test again, so the episode at which the last agent freezes need not be the end (seed 1
  // goes on: the previous rule, "all frozen once", ended it 11 episodes earlier).
  int converged = 0, went_on = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    TrainParams p = short_params(ArchKind::distributed, 5, 0);
    p.seed = seed;
    p.plateau.start = 20;
    p.plateau.window = 10;
    p.plateau.decimals = 3;
    Trainer t(p);
    int all_frozen = -1;  // first episode of the last attempt that ended with every agent frozen
    while (t.phase() == TrainPhase::training) {
      const EpisodeReport r = t.advance();
      if (r.row->attempt != t.attempts()) all_frozen = -1;
      else if (r.frozen_tables == 5 && all_frozen < 0) all_frozen = r.row->episode;
    }
    if (t.converged_episode() < 0) continue;
    ++converged;
    // Each table's G over the converged attempt, episode by episode.
    std::vector<std::vector<double>> g(5);
    for (const CurveRow& r : t.curve())
      if (r.phase == TrainPhase::training && r.attempt == t.attempts())
        for (size_t k = 0; k < 5; ++k) g[k].push_back(r.g[k]);
    const int end = t.converged_episode();
    ASSERT_EQ(static_cast<int>(g[0].size()), end);
    for (int e = p.plateau.start; e <= end; ++e) {
      int passing = 0;
      for (const auto& gk : g) passing += at_plateau(std::span(gk).first(static_cast<size_t>(e)), p.plateau);
      if (e < end) EXPECT_LT(passing, 5) << "seed " << seed << ": every agent passed at episode " << e << " already";
      else EXPECT_EQ(passing, 5) << "seed " << seed << ": ended at episode " << e;
    }
    went_on += all_frozen > 0 && all_frozen < end;
  }
  EXPECT_GT(converged, 0) << "no seed reached the plateau";
  EXPECT_GT(went_on, 0) << "no seed where the rule mattered (every agent frozen, one not passing)";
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


// Long episodes whose length is not a multiple of the CPG's re-synchronisation period, so that a
// pause falls inside episodes and between chunks that are not episode-aligned.
TrainParams long_episode_params(ArchKind kind = ArchKind::hive, int suckers = 5) {
  TrainParams p = testing::short_protocol(kind, suckers, 0);
  p.steps_per_episode = 150001;
  p.exploration_steps = 100003;
  p.schedule.episodes = 4;
  p.max_episodes = 4;
  p.max_attempts = 1;
  p.plateau.start = 3;
  p.plateau.window = 2;
  p.exploration_episodes = 3;
  return resolve(p);
}

TEST(Trainer, PausingInsideEpisodesChangesNoBit) {
  const TrainParams p = long_episode_params();
  Trainer whole(p), paused(p);
  run_to_end(whole);
  int pauses = 0;
  while (!paused.done()) {
    const EpisodeReport r = paused.advance([] { return true; });
    if (r.paused) {
      ++pauses;
      EXPECT_EQ(r.row, nullptr);
      EXPECT_GT(paused.episode_progress(), 0);
      EXPECT_TRUE(paused.checkpointable()) << "a pause must fall where save() can be taken";
    }
  }
  EXPECT_GT(pauses, 10);
  ASSERT_EQ(paused.curve().size(), whole.curve().size());
  for (size_t i = 0; i < whole.curve().size(); ++i) EXPECT_EQ(paused.curve()[i].g, whole.curve()[i].g) << "row " << i;
  EXPECT_EQ(paused.learning_steps(), whole.learning_steps());
  ASSERT_EQ(paused.policies().policies().size(), whole.policies().policies().size());
  for (size_t i = 0; i < whole.policies().policies().size(); ++i)
    EXPECT_EQ(paused.policies().policies()[i].velocity, whole.policies().policies()[i].velocity);
  for (size_t k = 0; k < whole.learner().tables().size(); ++k) {
    const auto a = whole.learner().tables()[k].values(), b = paused.learner().tables()[k].values();
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << "table " << k;
  }
}

// Every entry of every table equal (a keyed table's unvisited rows included), and the rows held.
void expect_same_tables(const Trainer& a, const Trainer& b) {
  ASSERT_EQ(a.learner().tables().size(), b.learner().tables().size());
  for (size_t k = 0; k < a.learner().tables().size(); ++k) {
    const QTable& x = a.learner().tables()[k];
    const QTable& y = b.learner().tables()[k];
    EXPECT_EQ(x.resident_row_count(), y.resident_row_count()) << "table " << k;
    for (std::uint32_t s = 0; s < x.states(); ++s)
      for (std::uint32_t act = 0; act < x.actions(); ++act)
        ASSERT_EQ(x.value(s, act), y.value(s, act)) << "table " << k << " row " << s << " action " << act;
  }
}

using testing::reload;

void expect_saved_inside_an_episode_finishes_bit_for_bit(const TrainParams& p) {
  Trainer whole(p);
  run_to_end(whole);
  // Pause in the middle of the second training episode, save, and continue in a new trainer.
  Trainer first(p);
  int polls = 0;
  EpisodeReport r;
  do r = first.advance([&] { return ++polls == 4; });
  while (!r.paused && !first.done());
  ASSERT_TRUE(r.paused) << "the run ended before its fourth poll";
  ASSERT_GT(first.episode_progress(), 0);
  Trainer second(p);
  reload(first, second);
  EXPECT_EQ(second.episode_progress(), first.episode_progress());
  run_to_end(second);
  ASSERT_EQ(second.curve().size(), whole.curve().size());
  EXPECT_EQ(second.curve().back().g, whole.curve().back().g);
  expect_same_tables(whole, second);
}

TEST(Trainer, SavedInsideAnEpisodeLoadsAndFinishesBitForBit) {
  expect_saved_inside_an_episode_finishes_bit_for_bit(long_episode_params());
}

// Central's table is keyed: the checkpoint holds its key, its visited rows and their values.
TEST(Trainer, CentralSavedInsideAnEpisodeLoadsAndFinishesBitForBit) {
  expect_saved_inside_an_episode_finishes_bit_for_bit(long_episode_params(ArchKind::central, 6));
}

// Every stored policy is a unique one by index: the training policy first, then the greedy
// policy of each exploration episode, whose speeds make the collapse test.
TEST(Trainer, RecordsWhichPolicyEachExplorationEpisodeEndedWith) {
  Trainer t(testing::short_protocol(ArchKind::hive, 5, 1));
  run_to_end(t);
  const auto& seq = t.policies().sequence();
  const auto& ps = t.policies().policies();
  ASSERT_EQ(static_cast<int>(seq.size()), t.policies().total());
  ASSERT_NE(t.training_policy(), nullptr);
  EXPECT_EQ(seq.front(), 0);
  EXPECT_EQ(t.training_policy(), &ps.front());
  int collapse = -1;
  for (int e = 1; e < static_cast<int>(seq.size()); ++e) {
    ASSERT_GE(seq[static_cast<size_t>(e)], 0);
    EXPECT_EQ(t.exploration_velocity(e), ps[static_cast<size_t>(seq[static_cast<size_t>(e)])].velocity);
    EXPECT_LE(ps[static_cast<size_t>(seq[static_cast<size_t>(e)])].first_episode, e);
    if (collapse < 0 && t.exploration_velocity(e) < 0.5 * ps.front().velocity) collapse = e;
  }
  EXPECT_EQ(t.collapse_episode(), collapse);
  EXPECT_TRUE(std::isnan(t.exploration_velocity(0)));
  EXPECT_TRUE(std::isnan(t.exploration_velocity(static_cast<int>(seq.size()))));
}

// A checkpoint of format 5 has no policy sequence: it resumes to the same run, the episodes
// before it of unknown greedy policy.
TEST(Trainer, ResumesAFormatFiveCheckpointWithoutItsSequence) {
  const TrainParams p = testing::short_protocol(ArchKind::hive, 5, 1);
  Trainer whole(p);
  run_to_end(whole);
  Trainer first(p);
  while (!(first.phase() == TrainPhase::exploration && first.curve().back().phase == TrainPhase::exploration &&
           first.curve().back().episode == 2))
    first.advance();
  Trainer second(p);
  reload(first, second, 5);
  run_to_end(second);
  expect_same_tables(whole, second);
  ASSERT_EQ(second.policies().total(), whole.policies().total());
  EXPECT_EQ(second.training_policy()->velocity, whole.training_policy()->velocity);
  EXPECT_TRUE(std::isnan(second.exploration_velocity(1)));
  EXPECT_TRUE(std::isnan(second.exploration_velocity(2)));
  for (int e = 3; e < second.policies().total(); ++e) EXPECT_EQ(second.exploration_velocity(e), whole.exploration_velocity(e));
}

// retry_keeps_tables: the second attempt starts from the first one's learned values (the
// default draws new tables); the schedule and the longer episodes are the same either way.
TEST(Trainer, RetryKeepsTheLearnedTablesOnlyWhenAsked) {
  TrainParams p = testing::short_protocol(ArchKind::hive, 5, 0);
  p.plateau.threshold = 1e-12;  // never a plateau: attempt 1 ends in a retry
  p.plateau.decimals = 15;
  p = resolve(p);
  TrainParams keeps = p, one = p;
  keeps.retry_keeps_tables = true;
  one.max_attempts = 1;  // the same first attempt, then exploration: its tables as attempt 1 left them
  Trainer a(keeps), b(p), c(one);
  for (int e = 0; e < p.max_episodes; ++e) {
    a.advance();
    b.advance();
    c.advance();
  }
  ASSERT_EQ(a.attempts(), 2);
  ASSERT_EQ(b.attempts(), 2);
  const auto qa = a.learner().tables()[0].values(), qb = b.learner().tables()[0].values(),
             qc = c.learner().tables()[0].values();
  EXPECT_TRUE(std::equal(qa.begin(), qa.end(), qc.begin(), qc.end())) << "the kept tables are attempt 1's";
  EXPECT_FALSE(std::equal(qb.begin(), qb.end(), qc.begin(), qc.end())) << "by default a retry draws new tables";
  a.advance();
  b.advance();
  EXPECT_EQ(a.curve().back().attempt, 2);
  EXPECT_EQ(a.curve().back().steps, b.curve().back().steps) << "longer episodes either way";
  EXPECT_EQ(a.curve().back().epsilon, b.curve().back().epsilon) << "the schedule restarts either way";
}

// A keyed table's visited rows are held against max_table_gb as they are written.
TEST(Trainer, CentralStopsWhenItsVisitedRowsExceedTheMemoryLimit) {
  TrainParams p = testing::short_protocol(ArchKind::central, 8, 0);
  p.max_table_gb = 1e-5;  // 10 KB: the bookkeeping (1.4 KB) and three rows of 2.5 KB
  ASSERT_TRUE(validate(p).empty()) << validate(p).message;
  Trainer t(p);
  std::string why;
  try {
    run_to_end(t);
  } catch (const TableMemoryError& e) {
    why = e.what();
  }
  EXPECT_NE(why.find("max_table_gb"), std::string::npos) << why;
  EXPECT_LE(t.learner().table_bytes_held(), 1e4 + q_table_bytes(1, 256));
}

// A checkpoint's steps per episode is what its attempt gives: a corrupt LLONG_MAX is refused,
// rather than loaded to overflow (undefined) on the next retry's added steps.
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

// The fuzzer's checkpoint (fuzz/corpus/checkpoint/state_huge_g_count, for the fuzz fixture's
// run: hive, 4 suckers, protocol defaults) whose count of G curves is 2^27: refused before
// anything is allocated for it (reserving first would take 3 GB).
TEST(Trainer, LoadRefusesAHugeCountBeforeAllocatingIt) {
  const std::string fuzzed = read_file(std::filesystem::path(CRAWLERLAB_LEARNING_TEST_DATA) / "checkpoint_huge_g_count.bin");
  const auto path = std::filesystem::temp_directory_path() / ("crawlerlab_trainer_huge_" + std::to_string(::getpid()));
  write_file_atomic(path, fuzzed.substr(1));  // its first byte picks the fuzz target's layer
  TrainParams p;
  p.arch = ArchKind::hive;
  p.crawler.suckers = 4;
  Trainer t(resolve(p));
  rusage before{}, after{};
  ::getrusage(RUSAGE_SELF, &before);
  BinaryReader r(path);
  std::string why;
  try {
    t.load(r);
  } catch (const FileError& e) {
    why = e.what();
  }
  ::getrusage(RUSAGE_SELF, &after);
  // Refused for its count, not for a field before it: the file still matches the layout.
  EXPECT_NE(why.find("G curves"), std::string::npos) << why;
  EXPECT_LT(after.ru_maxrss - before.ru_maxrss, 512L * 1024) << "KB of peak memory grown by a refused load";
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace crawlerlab
