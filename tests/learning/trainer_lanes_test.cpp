// TrainerLanes: the training phase of eight runs of one point played in lanes, then their
// exploration, gives each run bit for bit what it gives alone: the same learning curve, Q tables, stored policies and
// generator, with members leaving the lanes at different episodes and attempts, with pauses
// inside episodes that save and reload every run into new trainers, and for every
// architecture of one-sucker agents: hive, distributed, cc and cc-hive with K = Ns.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "learning/trainer.h"
#include "learning/trainer_lanes.h"
#include "short_protocol.h"
#include "trainer_reload.h"

namespace crawlerlab {
namespace {

constexpr int kRuns = 8;

// The short protocol with episodes that end off the CPG's re-synchronisations (600 steps), so
// that the lanes carry their crawlers across episode ends, and a plateau test that some seeds
// pass in the first attempt and others do not.
// With `long_episodes`, episodes longer than the chunks a pause falls between (70 000 steps),
// and few of them. `centers` 0: one sucker per centre for the centre architectures.
TrainParams lane_params(ArchKind kind, std::uint64_t seed, bool long_episodes = false, int centers = 0) {
  const int ns = kind == ArchKind::distributed || kind == ArchKind::cc ? 6 : 7;
  TrainParams p = testing::short_protocol(kind, ns, has_centers(kind) ? (centers > 0 ? centers : ns) : 0);
  p.steps_per_episode = 600;
  p.retry_extra_steps = 300;
  p.plateau.start = 40;
  p.plateau.window = 10;
  // Blind centres (cc with K = Ns) earn almost nothing: a finer plateau, which they pass at
  // different episodes.
  // Keyed tables (central, centres of several suckers) learn faster: finer still.
  p.plateau.threshold = !one_sucker_agents(p.spec()) ? 0.005 : kind == ArchKind::cc ? 0.02 : 0.05;
  if (long_episodes) testing::long_episodes(p);
  p.exploration_episodes = 6;
  p.seed = seed;
  return resolve(p);
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void expect_same_run(const Trainer& a, const Trainer& b, int run) {
  SCOPED_TRACE("run " + std::to_string(run));
  ASSERT_TRUE(a.done() && b.done());
  EXPECT_EQ(a.attempts(), b.attempts());
  EXPECT_EQ(a.converged_episode(), b.converged_episode());
  EXPECT_EQ(a.learning_steps(), b.learning_steps());
  ASSERT_EQ(a.curve().size(), b.curve().size());
  for (size_t i = 0; i < a.curve().size(); ++i) {
    const CurveRow &x = a.curve()[i], &y = b.curve()[i];
    ASSERT_EQ(x.phase, y.phase) << "row " << i;
    ASSERT_EQ(x.attempt, y.attempt) << "row " << i;
    ASSERT_EQ(x.episode, y.episode) << "row " << i;
    ASSERT_EQ(x.steps, y.steps) << "row " << i;
    ASSERT_EQ(x.g.size(), y.g.size());
    for (size_t k = 0; k < x.g.size(); ++k) ASSERT_TRUE(same_bits(x.g[k], y.g[k])) << "row " << i << " G_" << k;
  }
  const auto &ta = a.learner().tables(), &tb = b.learner().tables();
  ASSERT_EQ(ta.size(), tb.size());
  for (size_t t = 0; t < ta.size(); ++t) {
    if (ta[t].keyed()) {
      // The live rows: what a checkpoint keeps (a row held but not live is written again when
      // next visited).
      ASSERT_TRUE(tb[t].keyed());
      for (std::uint32_t s = 0; s < ta[t].states(); ++s) {
        ASSERT_EQ(ta[t].live(s), tb[t].live(s)) << "table " << t << " row " << s;
        if (!ta[t].live(s)) continue;
        ASSERT_EQ(ta[t].greedy_live(s), tb[t].greedy_live(s)) << "table " << t << " row " << s;
        const auto ra = ta[t].row_values(s), rb = tb[t].row_values(s);
        for (size_t k = 0; k < ra.size(); ++k) ASSERT_TRUE(same_bits(ra[k], rb[k])) << "table " << t << " row " << s << " action " << k;
      }
      continue;
    }
    const auto va = ta[t].values(), vb = tb[t].values();
    ASSERT_EQ(va.size(), vb.size());
    for (size_t k = 0; k < va.size(); ++k) ASSERT_TRUE(same_bits(va[k], vb[k])) << "table " << t << " entry " << k;
  }
  const auto &pa = a.policies().policies(), &pb = b.policies().policies();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) {
    EXPECT_EQ(flatten(pa[i].policy), flatten(pb[i].policy)) << "policy " << i;
    EXPECT_EQ(pa[i].multiplicity, pb[i].multiplicity) << "policy " << i;
    EXPECT_TRUE(same_bits(pa[i].velocity, pb[i].velocity)) << "policy " << i;
  }
  EXPECT_EQ(a.policies().sequence(), b.policies().sequence());
}

// What `from` saves, loaded into a new trainer of its parameters, as a checkpoint is.
std::unique_ptr<Trainer> reloaded(const Trainer& from) {
  auto to = std::make_unique<Trainer>(from.params());
  testing::reload(from, *to);
  return to;
}

// Trains `kRuns` seeds of `kind` alone and in lanes and compares each run. With
// `reload_every`, the lanes pause every third chunk, and at every `reload_every`-th pause each
// run is saved and loaded into a new trainer, and new lanes take those (long episodes).
void expect_lanes_match_alone(ArchKind kind, int reload_every, int centers = 0) {
  std::vector<std::unique_ptr<Trainer>> alone, lanes;
  for (int r = 0; r < kRuns; ++r) {
    const TrainParams p = lane_params(kind, 100 + static_cast<std::uint64_t>(r), reload_every > 0, centers);
    alone.push_back(std::make_unique<Trainer>(p));
    lanes.push_back(std::make_unique<Trainer>(p));
  }
  for (auto& t : alone)
    while (!t->done()) t->advance();

  // Plays `members` in lanes until every one has left them; returns the (attempt, episode)
  // pairs where members left.
  int polls = 0, pauses = 0;
  const auto play = [&](std::vector<Trainer*> members) {
    std::set<std::pair<int, int>> left_at;
    for (size_t i = 1; i < members.size(); ++i) EXPECT_TRUE(TrainerLanes::can_share(*members[0], *members[i]));
    auto group = std::make_unique<TrainerLanes>(members);
    while (!group->empty()) {
      const std::vector<Trainer*> before = group->members();
      const TrainPhase phase = before.front()->phase();
      const auto reports = group->advance(reload_every ? std::function<bool()>([&] { return ++polls % 3 == 0; })
                                                       : std::function<bool()>());
      EXPECT_EQ(reports.size(), before.size());
      if (reports.front().paused) {
        for (const auto& r : reports) EXPECT_TRUE(r.paused);
        if (++pauses % reload_every != 0) continue;
        // Every member saved and loaded into a new trainer, and new lanes from those.
        std::vector<Trainer*> again;
        for (Trainer* t : before) {
          for (auto& owned : lanes) {
            if (owned.get() != t) continue;
            owned = reloaded(*t);
            EXPECT_TRUE(TrainerLanes::can_enter(*owned));
            again.push_back(owned.get());
          }
        }
        group = std::make_unique<TrainerLanes>(again);
        continue;
      }
      for (size_t i = 0; i < before.size(); ++i) {
        EXPECT_FALSE(reports[i].paused);
        if (!reports[i].row) {
          ADD_FAILURE() << "no curve row";
          return left_at;
        }
        if (before[i]->phase() != phase) left_at.insert({reports[i].row->attempt, reports[i].row->episode});
      }
    }
    return left_at;
  };
  std::vector<Trainer*> members;
  for (auto& t : lanes) members.push_back(t.get());
  const auto left_training = play(members);
  ASSERT_FALSE(::testing::Test::HasFailure());
  // Exploration restarts every crawler: the runs that left training apart, even in different
  // attempts, share lanes again from its start.
  members.clear();
  for (auto& t : lanes) {
    ASSERT_TRUE(TrainerLanes::waits_to_explore(*t));
    members.push_back(t.get());
  }
  const auto left_exploration = play(members);
  for (auto& t : lanes) ASSERT_TRUE(t->done());
  for (int r = 0; r < kRuns; ++r) expect_same_run(*alone[static_cast<size_t>(r)], *lanes[static_cast<size_t>(r)], r);
  if (reload_every) {
    EXPECT_GE(pauses, reload_every);  // at least one reload
  } else {
    // The runs left the lanes at different episodes: the lanes shrank while others trained on.
    EXPECT_GT(left_training.size(), 1u);
  }
  // Every run explored for the same episodes and left the lanes at the last.
  ASSERT_FALSE(left_exploration.empty());
  for (const auto& [attempt, episode] : left_exploration) EXPECT_EQ(episode, lanes.front()->params().exploration_episodes);
}

TEST(TrainerLanes, HiveRunsTrainInLanesBitForBitAsAlone) { expect_lanes_match_alone(ArchKind::hive, 0); }

TEST(TrainerLanes, DistributedRunsTrainInLanesBitForBitAsAlone) { expect_lanes_match_alone(ArchKind::distributed, 0); }

TEST(TrainerLanes, CentresOfOneSuckerTrainInLanesBitForBitAsAlone) {
  expect_lanes_match_alone(ArchKind::cc, 0);
  expect_lanes_match_alone(ArchKind::cc_hive, 0);
}

// Keyed tables: central, centres of two and of three suckers.
TEST(TrainerLanes, CentralRunsTrainInLanesBitForBitAsAlone) { expect_lanes_match_alone(ArchKind::central, 0, 1); }
TEST(TrainerLanes, CentresOfTwoSuckersTrainInLanesBitForBitAsAlone) { expect_lanes_match_alone(ArchKind::cc, 0, 3); }
TEST(TrainerLanes, HiveCentresOfSevenSuckersTrainInLanesBitForBitAsAlone) { expect_lanes_match_alone(ArchKind::cc_hive, 0, 1); }

TEST(TrainerLanes, PausedSavedAndReloadedTheyStillMatch) {
  expect_lanes_match_alone(ArchKind::hive, 2);
  expect_lanes_match_alone(ArchKind::distributed, 3);
  expect_lanes_match_alone(ArchKind::central, 1, 1);
}

TEST(TrainerLanes, RefusesRunsThatCannotShareLanes) {
  Trainer hive(lane_params(ArchKind::hive, 1)), other_seed(lane_params(ArchKind::hive, 2));
  EXPECT_TRUE(TrainerLanes::can_share(hive, other_seed));
  TrainParams longer = lane_params(ArchKind::hive, 3);
  longer.steps_per_episode = 900;
  Trainer longer_episodes(longer);
  EXPECT_FALSE(TrainerLanes::can_share(hive, longer_episodes));
  Trainer central(testing::short_protocol(ArchKind::central, 6, 1));
  EXPECT_TRUE(TrainerLanes::can_enter(central));
  Trainer cc_of_two(testing::short_protocol(ArchKind::cc, 6, 3)), cc_of_three(testing::short_protocol(ArchKind::cc, 6, 2));
  EXPECT_TRUE(TrainerLanes::can_enter(cc_of_two));
  EXPECT_FALSE(TrainerLanes::can_share(cc_of_two, cc_of_three)) << "two numbers of centres";
  EXPECT_FALSE(TrainerLanes::can_share(central, cc_of_three)) << "two architectures";
  EXPECT_THROW(TrainerLanes({&hive, &longer_episodes}), std::invalid_argument);
  // One episode on: the two no longer stand at the same step.
  other_seed.advance();
  EXPECT_FALSE(TrainerLanes::can_share(hive, other_seed));
  // A run at the start of exploration shares lanes with exploring runs only, of the same
  // exploration episodes.
  Trainer explorer(lane_params(ArchKind::hive, 4)), fresh(lane_params(ArchKind::hive, 5));
  while (explorer.phase() == TrainPhase::training) explorer.advance();
  EXPECT_TRUE(TrainerLanes::waits_to_explore(explorer));
  EXPECT_FALSE(TrainerLanes::waits_to_explore(fresh));
  EXPECT_FALSE(TrainerLanes::can_share(explorer, fresh));
  EXPECT_TRUE(TrainerLanes::may_explore_with(explorer, fresh));
  TrainParams shorter = lane_params(ArchKind::hive, 6);
  shorter.exploration_steps /= 2;
  Trainer shorter_exploration(shorter);
  EXPECT_FALSE(TrainerLanes::may_explore_with(explorer, shorter_exploration));
  while (shorter_exploration.phase() == TrainPhase::training) shorter_exploration.advance();
  EXPECT_FALSE(TrainerLanes::can_share(explorer, shorter_exploration));
}

}  // namespace
}  // namespace crawlerlab
