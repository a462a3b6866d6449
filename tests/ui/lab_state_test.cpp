// The lab's model without any widget: interventions act on the next step, the speed read-out
// reacts to them, bad settings are refused with a message, history stays bounded, and a hive
// policy reads as a named-state table.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "io/atomic_file.h"

#include "learning/fixed_policies.h"
#include "ui/lab/lab_state.h"
#include "ui/lab/policy_table.h"

namespace crawlerlab::lab {
namespace {

TEST(LabState, ForcedSuckersOverrideTheController) {
  LabState state;
  state.set_override(0, SuckerOverride::adhere);
  state.set_override(5, SuckerOverride::release);
  for (int k = 0; k < 200; ++k) {
    state.step();
    ASSERT_EQ(state.crawler().adhesion()[0], 1);
    ASSERT_EQ(state.crawler().adhesion()[5], 0);
  }
  state.set_override(0, SuckerOverride::none);
  EXPECT_EQ(state.override_count(SuckerOverride::adhere), 0);
}

TEST(LabState, SpeedReadoutReactsToInterventions) {
  LabState state;  // reference-hive, Ns = 12
  for (int k = 0; k < 2000; ++k) state.step();
  EXPECT_GT(state.recent_speed(), 0.005);
  // Every sucker held down: the crawler cannot move, and the read-out falls to zero.
  for (int i = 0; i < state.crawler().suckers(); ++i) state.set_override(i, SuckerOverride::adhere);
  for (int k = 0; k < LabState::kSpeedWindow + 10; ++k) state.step();
  EXPECT_EQ(state.recent_speed(), 0.0);
  state.reset();
  EXPECT_EQ(state.override_count(SuckerOverride::adhere), 0);
  EXPECT_EQ(state.recent_speed(), 0.0);
}

TEST(LabState, RandomFailuresMarkFailingSuckers) {
  LabState state;
  state.set_random_failures(3);
  state.step();
  int failing = 0;
  for (auto f : state.failing()) failing += f;
  EXPECT_EQ(failing, 3);
}

TEST(LabState, RefusesBadSettingsAndKeepsTheOldOnes) {
  LabState state;
  LabSettings s = state.settings();
  s.controller = ControllerKind::train;
  s.arch = ArchKind::cc;
  s.centers = 5;  // does not divide 12
  const std::string err = state.apply(s);
  EXPECT_NE(err.find("centers"), std::string::npos) << err;
  EXPECT_EQ(state.settings().controller, ControllerKind::fixed);
  s = state.settings();
  s.controller = ControllerKind::file;
  s.policy_path = "no/such/policy.json";
  EXPECT_FALSE(state.apply(s).empty());
  EXPECT_EQ(state.settings().controller, ControllerKind::fixed);
}

TEST(LabState, HistoryStaysBounded) {
  LabState state;
  for (int k = 0; k < 5 * LabState::kHistorySteps + 7; ++k) state.step();
  EXPECT_GE(state.history().size(), static_cast<std::size_t>(LabState::kHistorySteps));
  EXPECT_LT(state.history().size(), static_cast<std::size_t>(2 * LabState::kHistorySteps));
}

TEST(LabState, LoadedHivePolicyFileCanBeSaved) {
  // A hive file plays as a shared local policy; the lab still knows it as a learned policy.
  const auto path = std::filesystem::temp_directory_path() / ("lab_hive_policy_" + std::to_string(::getpid()) + ".json");
  write_file_atomic(path, R"({"format": "crawlerlab-policy", "version": 1, "arch": "hive", "suckers": 12,
    "tables": [{"->|<-": 0, "->|->": 1, "<-|<-": 1, "<-|->": 0,
                "base|<-": 1, "base|->": 0, "->|tip": 0, "<-|tip": 1}]})");
  LabSettings s;
  s.controller = ControllerKind::file;
  s.policy_path = path.string();
  LabState state(s);
  const GreedyPolicy* p = state.played_policy();
  ASSERT_NE(p, nullptr) << state.status();
  EXPECT_EQ(p->spec.kind, ArchKind::hive);
  ASSERT_EQ(p->actions.size(), 1u);
  EXPECT_EQ(p->actions[0], (std::vector<std::uint32_t>{0, 1, 1, 0, 1, 0, 0, 1}));
  // Back to a fixed policy: nothing learned to save.
  s.controller = ControllerKind::fixed;
  ASSERT_EQ(state.apply(s), "") << state.status();
  EXPECT_EQ(state.played_policy(), nullptr);
  std::filesystem::remove(path);
}

TEST(PolicyTable, HivePolicyReadsAsNamedStates) {
  GreedyPolicy p;
  p.spec = {ArchKind::hive, 12, 1};
  const StateActions ref = reference_hive_actions();
  p.actions.emplace_back(ref.begin(), ref.end());
  const PolicyTable t = policy_table(p);
  ASSERT_EQ(t.columns.size(), 1u);
  ASSERT_EQ(t.states.size(), 8u);
  for (int s = 0; s < kNamedStates; ++s) {
    const bool adhere = t.states[s] == "<-|<-" || t.states[s] == "base|<-" || t.states[s] == "<-|tip";
    EXPECT_EQ(t.cells[s][0], adhere ? PolicyCell::adhere : PolicyCell::idle) << t.states[s];
  }
}

}  // namespace
}  // namespace crawlerlab::lab
