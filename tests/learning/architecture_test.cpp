// Architectures map spring bits to table states and table actions to adhesion, with the first
// spring and the first sucker as the most significant bits; specs are validated.
#include <gtest/gtest.h>

#include <vector>

#include "engine/local_state.h"
#include "learning/architecture.h"
#include "learning/train_params.h"

namespace crawlerlab {
namespace {

TEST(Architecture, HiveStatesAreTheNamedStates) {
  auto a = make_architecture({ArchKind::hive, 5, 0});
  const std::vector<std::uint8_t> bits = {0, 1, 0, 1};  // 4 springs
  std::vector<std::uint32_t> s(5);
  a->observe(bits, s);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(s[static_cast<size_t>(i)], static_cast<std::uint32_t>(named_state(bits, 5, i))) << i;
  EXPECT_EQ(a->tables().size(), 1u);
  EXPECT_EQ(a->tables()[0].states, 8u);
}

TEST(Architecture, DistributedTablesAreTwoFourTwo) {
  auto a = make_architecture({ArchKind::distributed, 4, 0});
  ASSERT_EQ(a->tables().size(), 4u);
  EXPECT_EQ(a->tables()[0].states, 2u);
  EXPECT_EQ(a->tables()[1].states, 4u);
  EXPECT_EQ(a->tables()[3].states, 2u);
  const std::vector<std::uint8_t> bits = {1, 0, 1};
  std::vector<std::uint32_t> s(4);
  a->observe(bits, s);
  EXPECT_EQ(s, (std::vector<std::uint32_t>{1, 2, 1, 1}));  // base|->, <-|<-, ->|->, <-|tip
}

TEST(Architecture, CentresUseFirstSpringAndFirstSuckerAsMostSignificantBits) {
  auto a = make_architecture({ArchKind::cc, 6, 2});  // n = 3: springs 0-1 and 3-4; spring 2 ignored
  ASSERT_EQ(a->tables().size(), 2u);
  EXPECT_EQ(a->tables()[0].states, 4u);
  EXPECT_EQ(a->tables()[0].actions, 8u);
  const std::vector<std::uint8_t> bits = {1, 0, 1, 0, 1};
  std::vector<std::uint32_t> s(2);
  a->observe(bits, s);
  EXPECT_EQ(s, (std::vector<std::uint32_t>{0b10, 0b01}));
  std::vector<std::uint8_t> adh(6);
  const std::vector<std::uint32_t> act = {0b100, 0b011};
  a->actuate(act, adh);
  EXPECT_EQ(adh, (std::vector<std::uint8_t>{1, 0, 0, 0, 1, 1}));
  EXPECT_EQ(make_architecture({ArchKind::cc_hive, 6, 2})->tables().size(), 1u);
}

TEST(Architecture, CentersMustDivideSuckers) {
  EXPECT_EQ(validate(ArchSpec{ArchKind::cc, 12, 5}).field, "centers");
  EXPECT_TRUE(validate(ArchSpec{ArchKind::cc, 12, 4}).empty());
  EXPECT_THROW(make_architecture({ArchKind::cc, 12, 5}), std::invalid_argument);
}

TEST(TrainParams, CentralAt15FitsAndAt16IsRefused) {
  TrainParams p;
  p.arch = ArchKind::central;
  p.crawler.suckers = 15;
  EXPECT_TRUE(validate(resolve(p)).empty()) << validate(resolve(p)).message;
  EXPECT_NEAR(table_memory_bytes(resolve(p).spec()), 5.37e9, 0.01e9);
  p.crawler.suckers = 16;
  const FieldError err = validate(resolve(p));
  EXPECT_EQ(err.field, "max_table_gb") << err.message;
  EXPECT_NE(err.message.find("21.5 GB"), std::string::npos) << err.message;
}

TEST(TrainParams, ResolveFillsTheArchitectureDefaults) {
  TrainParams p;
  p.arch = ArchKind::cc;
  p.centers = 2;
  p = resolve(p);
  EXPECT_EQ(p.steps_per_episode, 100000);
  EXPECT_EQ(p.exploration_steps, 20000);
  EXPECT_EQ(p.exploration_alpha, 0.01);
  p = TrainParams{};
  p.arch = ArchKind::central;
  p = resolve(p);
  EXPECT_EQ(p.steps_per_episode, 1000000);
  EXPECT_EQ(p.centers, 1);
  EXPECT_EQ(p.plateau.threshold, 0.005);
  EXPECT_EQ(p.exploration_epsilon, 0.1);
}

}  // namespace
}  // namespace crawlerlab
