// Turning a learned policy into a controller: a hive policy plays as the shared named-state
// table (so also on the periodic ring), and policies that cannot play a crawler say why.
#include "learning/policy_controller.h"

#include <gtest/gtest.h>

#include "learning/evaluation.h"
#include "learning/fixed_policies.h"
#include "learning/local_policy.h"

namespace crawlerlab {
namespace {

// The hive policy whose table is reference-hive's (pi_H).
GreedyPolicy reference_hive_policy(int suckers) {
  GreedyPolicy g;
  g.spec = {ArchKind::hive, suckers, 1};
  const StateActions ref = reference_hive_actions();
  g.actions.push_back(std::vector<std::uint32_t>(ref.begin(), ref.end()));
  return g;
}

// A distributed policy that never adheres.
GreedyPolicy idle_distributed_policy(int suckers) {
  GreedyPolicy g;
  g.spec = {ArchKind::distributed, suckers, 1};
  for (const auto& shape : table_shapes(g.spec)) g.actions.emplace_back(shape.states, 0u);
  return g;
}

TEST(PolicyController, HivePlaysAsReferenceHiveOnOpenCrawlerAndRing) {
  for (bool periodic : {false, true}) {
    CrawlerParams p;
    p.periodic = periodic;
    PolicyController played = make_policy_controller(reference_hive_policy(12), "hive policy (test)", p);
    ASSERT_EQ(played.error, PolicyMismatch::none) << played.message;
    ASSERT_NE(played.controller, nullptr);
    EXPECT_NE(dynamic_cast<LocalPolicy*>(played.controller.get()), nullptr);
    EXPECT_EQ(played.controller->name(), "hive policy (test)");
    auto ref = make_fixed_policy("reference-hive", p);
    EXPECT_EQ(evaluate(p, *played.controller).velocity, evaluate(p, *ref).velocity) << "periodic " << periodic;
  }
}

TEST(PolicyController, OtherArchitecturesPlayAsGreedyControllers) {
  CrawlerParams p;
  PolicyController played = make_policy_controller(idle_distributed_policy(12), "d", p);
  ASSERT_EQ(played.error, PolicyMismatch::none);
  EXPECT_NE(dynamic_cast<GreedyController*>(played.controller.get()), nullptr);
}

TEST(PolicyController, RefusesAnotherNumberOfSuckers) {
  CrawlerParams p;
  p.suckers = 12;
  PolicyController played = make_policy_controller(reference_hive_policy(5), "h", p);
  EXPECT_EQ(played.error, PolicyMismatch::suckers);
  EXPECT_EQ(played.controller, nullptr);
  EXPECT_EQ(played.message, "is a policy for 5 suckers, the crawler has 12");
}

TEST(PolicyController, RefusesDistributedOnTheRing) {
  CrawlerParams p;
  p.periodic = true;
  PolicyController played = make_policy_controller(idle_distributed_policy(12), "d", p);
  EXPECT_EQ(played.error, PolicyMismatch::periodic);
  EXPECT_EQ(played.controller, nullptr);
  EXPECT_NE(played.message.find("periodic"), std::string::npos) << played.message;
}

}  // namespace
}  // namespace crawlerlab
