// A sweep's progress line: counts, and an ETA that learns each kind of run's seconds per unit
// of expected cost (run_cost misjudges kinds of run and seeds in lanes differently) and
// counts a process's time once over the runs that shared it.
#include "runner/progress.h"

#include <gtest/gtest.h>

namespace crawlerlab {
namespace {

// Runs of the given architectures (sucker agents, or central), each of the given cost, of 12
// suckers or `suckers`.
SweepGrid grid_of(const std::vector<std::pair<ArchKind, double>>& runs, const std::vector<int>& suckers = {}) {
  SweepGrid g;
  for (const auto& [arch, cost] : runs) {
    SweepRun r;
    r.name = "run" + std::to_string(g.runs.size());
    r.params.arch = arch;
    r.params.centers = arch == ArchKind::central ? 1 : 0;
    if (g.runs.size() < suckers.size()) r.params.crawler.suckers = suckers[g.runs.size()];
    r.cost = cost;
    g.runs.push_back(r);
  }
  return g;
}

RunOutcome trained() {
  RunOutcome o;
  o.result = RunOutcome::Result::trained;
  return o;
}

TEST(SweepProgress, EachKindOfRunTakesItsOwnRate) {
  // Central's runs take 1 s a unit of cost, the hive's 4 s: the hive's left after central's
  // are not timed at central's rate once one of them has finished.
  const SweepGrid g = grid_of({{ArchKind::central, 100}, {ArchKind::central, 100}, {ArchKind::hive, 10},
                               {ArchKind::hive, 10}, {ArchKind::hive, 10}});
  double t = 0;
  SweepTally tally(g, {0, 1, 2, 3, 4}, 1, [&t] { return t; });
  EXPECT_LT(tally.eta_seconds(), 0);
  EXPECT_NE(tally.line().find("ETA after the first run"), std::string::npos) << tally.line();
  for (int r : {0, 1}) {
    tally.started({r});
    t += 100;
    tally.finished(r, trained());
  }
  // No hive run seen yet: every run's rate, central's.
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 30);
  tally.started({2});
  t += 40;
  tally.finished(2, trained());
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 80);
  EXPECT_NE(tally.line().find("ETA 1m20s"), std::string::npos) << tally.line();
  // Half of a running run's estimate is behind it.
  tally.started({3});
  t += 20;
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 60);
  // A run past its estimate counts as nearly done, not as time ahead.
  t += 100;
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 40);
  tally.finished(3, trained());
  tally.started({4});
  t += 1;
  tally.finished(4, trained());
  EXPECT_NE(tally.line().find("all done"), std::string::npos) << tally.line();
  EXPECT_EQ(tally.trained(), 5);
}

TEST(SweepProgress, ATableOfAnotherShapeTakesItsArchitecturesRateTillOneIsTrained) {
  // Central at Ns = 12 takes 2 s a unit, the hive 1 s, central at Ns = 10 3 s.
  const SweepGrid g = grid_of({{ArchKind::central, 100}, {ArchKind::hive, 100}, {ArchKind::central, 10},
                               {ArchKind::central, 10}},
                              {12, 12, 10, 10});
  double t = 0;
  SweepTally tally(g, {0, 1, 2, 3}, 1, [&t] { return t; });
  tally.started({0});
  t += 200;
  tally.finished(0, trained());
  tally.started({1});
  t += 100;
  tally.finished(1, trained());
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 40);  // central's 2 s a unit, not every run's 1.5
  tally.started({2});
  t += 30;
  tally.finished(2, trained());
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 30);
}

TEST(SweepProgress, RunsSharingAProcessShareItsTimeAndSlotsDivideTheWorkAhead) {
  // Four hive seeds in lanes in one process for 40 s: 10 s of the slot each, 1 s a unit.
  const SweepGrid g = grid_of({{ArchKind::hive, 10}, {ArchKind::hive, 10}, {ArchKind::hive, 10}, {ArchKind::hive, 10},
                               {ArchKind::hive, 10}, {ArchKind::hive, 10}, {ArchKind::hive, 10}, {ArchKind::hive, 10},
                               {ArchKind::hive, 10}, {ArchKind::hive, 10}});
  double t = 0;
  SweepTally tally(g, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, 2, [&t] { return t; });
  tally.started({0, 1, 2, 3});
  EXPECT_EQ(tally.running(), 4);
  t += 40;
  for (int r : {0, 1, 2, 3}) tally.finished(r, trained());
  // Six runs of 10 s left, on two slots.
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 30);
  RunOutcome complete;
  complete.result = RunOutcome::Result::complete;
  RunOutcome failed;
  failed.result = RunOutcome::Result::failed;
  tally.finished(4, complete);
  tally.finished(5, failed);
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 20);
  EXPECT_EQ(tally.failed(), 1);
  EXPECT_NE(tally.line().find("sweep: 6/10 runs (4 trained, 1 already complete), 1 failed"), std::string::npos)
      << tally.line();
}

TEST(SweepProgress, ARunHandedOutAgainWithNoOutcomeCountsOnce) {
  // Run 0 comes back busy (another invocation holds it) and is queued again; run 2 is still to
  // be handed out.
  const SweepGrid g = grid_of({{ArchKind::hive, 10}, {ArchKind::hive, 10}, {ArchKind::hive, 10}});
  double t = 0;
  SweepTally tally(g, {0, 1, 2}, 2, [&t] { return t; });
  tally.started({0});
  tally.started({1});
  t += 5;
  tally.started({0});
  EXPECT_EQ(tally.running(), 2);
  EXPECT_FALSE(tally.all_started());
  t += 10;
  tally.finished(1, trained());  // 1.5 s a unit
  EXPECT_EQ(tally.running(), 1);
  tally.started({2});
  EXPECT_TRUE(tally.all_started());
  // Run 0's time counts from when it was handed out again: 15 s, all of its estimate; run 2
  // has 10 s of its 15 s ahead, on two slots.
  t += 5;
  EXPECT_DOUBLE_EQ(tally.eta_seconds(), 5);
  RunOutcome complete;
  complete.result = RunOutcome::Result::complete;
  tally.finished(0, complete);
  tally.finished(2, trained());
  EXPECT_EQ(tally.running(), 0);
  EXPECT_NE(tally.line().find("sweep: 3/3 runs (2 trained, 1 already complete), 0 failed, 0 running | all done"),
            std::string::npos)
      << tally.line();
}

}  // namespace
}  // namespace crawlerlab
