// Architectures map spring bits to table states and table actions to adhesion, with the first
// spring and the first sucker as the most significant bits; specs are validated.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "engine/crawler.h"
#include "engine/local_state.h"
#include "engine/params.h"
#include "engine/random.h"
#include "learning/architecture.h"
#include "learning/q_learner.h"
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

// The training loop's word-at-a-time observation and actuation give centre_states' words and
// centre_adhesion's bytes for every centre size up to central at Ns = 16, and write nothing
// but zeros past the suckers.
TEST(Architecture, CentreWordsAreTheBytewiseStatesAndAdhesion) {
  Rng rng(7);
  for (int ns = 1; ns <= 16; ++ns) {
    for (int n = 1; n <= ns; ++n) {
      if (ns % n != 0) continue;
      const int centres = ns / n;
      for (int trial = 0; trial < 50; ++trial) {
        std::vector<std::uint8_t> bits(static_cast<size_t>(padded_lanes(ns)), 0);
        for (int k = 0; k < ns - 1; ++k) bits[static_cast<size_t>(k)] = static_cast<std::uint8_t>(rng.next() & 1u);
        std::vector<std::uint32_t> plain(static_cast<size_t>(centres)), words(plain.size()), actions(plain.size());
        centre_states(bits.data(), centres, n, plain.data());
        centre_states_words(bits.data(), centres, n, words.data());
        ASSERT_EQ(words, plain) << "ns " << ns << ", n " << n;
        for (auto& x : actions) x = static_cast<std::uint32_t>(rng.next() & ((1u << n) - 1));
        std::vector<std::uint8_t> bytewise(static_cast<size_t>(padded_lanes(ns)), 0), wordwise(bytewise.size(), 0xff);
        centre_adhesion(actions.data(), centres, n, bytewise.data());
        centre_adhesion_words(actions.data(), centres, n, wordwise.data());
        ASSERT_TRUE(std::equal(bytewise.begin(), bytewise.begin() + ns, wordwise.begin())) << "ns " << ns << ", n " << n;
        // Past the suckers: zeros where a word reached, the buffer's own bytes beyond.
        for (size_t i = static_cast<size_t>(ns); i < wordwise.size(); ++i)
          ASSERT_TRUE(wordwise[i] == 0 || wordwise[i] == 0xff) << i;
      }
    }
  }
}

// The lanes' observation and actuation give, in every lane, centre_state's word and
// centre_action_adhesion's bits of that lane's springs and actions, for every centre size up
// to central at Ns = 16.
TEST(Architecture, CentreLanesAreEachLanesStatesAndAdhesion) {
  constexpr int L = kCentreLanes;
  Rng rng(11);
  for (int ns = 1; ns <= 16; ++ns) {
    for (int n = 1; n <= ns; ++n) {
      if (ns % n != 0) continue;
      const int centres = ns / n;
      for (int trial = 0; trial < 20; ++trial) {
        std::vector<std::int64_t> bits(static_cast<size_t>(ns * L), 0);
        for (int k = 0; k < (ns - 1) * L; ++k) bits[static_cast<size_t>(k)] = static_cast<std::int64_t>(rng.next() & 1u);
        std::vector<std::uint64_t> states(static_cast<size_t>(centres * L), 99), actions(states.size());
        centre_states_lanes(bits.data(), centres, n, states.data());
        for (auto& x : actions) x = rng.next() & ((std::uint64_t{1} << n) - 1);
        std::vector<std::int64_t> adhesion(static_cast<size_t>(ns * L), 7);
        centre_adhesion_lanes(actions.data(), centres, n, adhesion.data());
        for (int l = 0; l < L; ++l)
          for (int c = 0; c < centres; ++c) {
            const auto at = static_cast<size_t>(c * L + l);
            ASSERT_EQ(states[at], centre_state<std::uint64_t>(c, n, [&](int k) { return bits[static_cast<size_t>(k * L + l)]; }))
                << "ns " << ns << ", n " << n << ", lane " << l << ", centre " << c;
            centre_action_adhesion(actions[at], c, n, [&](int i, std::uint64_t b) {
              ASSERT_EQ(adhesion[static_cast<size_t>(i * L + l)], static_cast<std::int64_t>(b)) << "lane " << l << ", sucker " << i;
            });
          }
      }
    }
  }
}

// Messages list the architectures from the one list that arch_from_name reads.
TEST(Architecture, JoinedNamesAreTheNamesArchFromNameTakes) {
  EXPECT_EQ(joined_arch_names(), "distributed, hive, cc, cc-hive, central");
  EXPECT_EQ(joined_arch_names(", ", " or "), "distributed, hive, cc, cc-hive or central");
  EXPECT_EQ(joined_arch_names("|", "|"), "distributed|hive|cc|cc-hive|central");
  for (std::string_view n : arch_names()) EXPECT_EQ(arch_name(*arch_from_name(n)), n);
}

TEST(Architecture, CentersMustDivideSuckers) {
  EXPECT_EQ(validate(ArchSpec{ArchKind::cc, 12, 5}).field, "centers");
  EXPECT_TRUE(validate(ArchSpec{ArchKind::cc, 12, 4}).empty());
  EXPECT_THROW(make_architecture({ArchKind::cc, 12, 5}), std::invalid_argument);
}

// Centres of 64 suckers or more are refused without an undefined shift (a fuzzer finding: 846
// suckers on 2 centres; the ASan + UBSan stage stops on the shift).
TEST(Architecture, HugeCentresAreRefusedNamingCenters) {
  for (int ns : {34, 128, 846, 4096}) {
    const FieldError e = validate(ArchSpec{ArchKind::cc_hive, ns, 2});
    EXPECT_EQ(e.field, "centers") << ns;
    EXPECT_NE(e.message.find("<= 16"), std::string::npos) << e.message;
  }
  EXPECT_EQ(validate(ArchSpec{ArchKind::central, 100, 1}).field, "suckers");
}

// The tables' values as vectors, to compare whole tables.
std::vector<std::vector<double>> table_values(const QLearner& l) {
  std::vector<std::vector<double>> v;
  // Entry by entry: a keyed table (more than two actions) holds only the rows it visited.
  for (const auto& t : l.tables()) {
    v.emplace_back();
    for (std::uint32_t s = 0; s < t.states(); ++s)
      for (std::uint32_t a = 0; a < t.actions(); ++a) v.back().push_back(t.value(s, a));
  }
  return v;
}

TEST(QInit, SharedDistributedCopiesOneInnerDrawAndDrawsTheEndsApart) {
  auto a = make_architecture({ArchKind::distributed, 6, 0});
  QLearner shared(*a), independent(*a);
  Rng rs(11), ri(11);
  shared.randomize(rs, QInit::shared);
  independent.randomize(ri, QInit::independent);
  const auto s = table_values(shared), i = table_values(independent);
  // Inner suckers 1..4 start from one table; the tail's, the head's and the inner draw differ.
  for (int k = 2; k <= 4; ++k) EXPECT_EQ(s[static_cast<size_t>(k)], s[1]) << "inner sucker " << k;
  EXPECT_NE(s[0], s[5]);
  EXPECT_NE(s[0], std::vector<double>(s[1].begin(), s[1].begin() + 4));
  // Draw order as in the authors' code: the base, one inner table, the tip. Independent draws
  // the same first two tables, then a new table per inner sucker.
  EXPECT_EQ(s[0], i[0]);
  EXPECT_EQ(s[1], i[1]);
  for (int k = 2; k <= 4; ++k) EXPECT_NE(i[static_cast<size_t>(k)], i[1]) << "inner sucker " << k;
  Rng after_inner(11);
  for (int k = 0; k < 2 * 2 + 4 * 2; ++k) after_inner.uniform();
  QTable tip(2, 2);
  tip.randomize(after_inner);
  EXPECT_EQ(s[5], std::vector<double>(tip.values().begin(), tip.values().end())) << "the tip is the third draw";
  for (const auto& t : s)
    for (double v : t) {
      EXPECT_GE(v, 0.0);
      EXPECT_LT(v, 1.0);
    }
}

TEST(QInit, SharedCentresStartFromOneDrawAndOneTableArchitecturesAreUnchanged) {
  auto cc = make_architecture({ArchKind::cc, 12, 3});
  QLearner shared(*cc), independent(*cc);
  Rng rs(5), ri(5);
  shared.randomize(rs, QInit::shared);
  independent.randomize(ri, QInit::independent);
  const auto s = table_values(shared), i = table_values(independent);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[1], s[0]);
  EXPECT_EQ(s[2], s[0]);
  EXPECT_EQ(s[0], i[0]);
  EXPECT_NE(i[1], i[0]);
  // hive, cc-hive and central have one table: shared and independent are the same draw.
  for (ArchSpec spec : {ArchSpec{ArchKind::hive, 8, 0}, ArchSpec{ArchKind::cc_hive, 8, 2}, ArchSpec{ArchKind::central, 6, 1}}) {
    auto a = make_architecture(spec);
    QLearner x(*a), y(*a);
    Rng rx(9), ry(9);
    x.randomize(rx, QInit::shared);
    y.randomize(ry, QInit::independent);
    EXPECT_EQ(table_values(x), table_values(y)) << arch_name(spec.kind);
  }
}

TEST(QLearner, AFrozenTableActsWithItsOwnEpsilonAndDoesNotLearn) {
  auto a = make_architecture({ArchKind::distributed, 5, 0});
  QLearner l(*a);
  Rng rng(3);
  l.randomize(rng, QInit::independent);
  const auto before = table_values(l);
  l.set_rates(0.1, 1.0);  // a learning agent would act at random and learn
  for (int k = 0; k < 5; ++k) l.freeze(k, 0.0);
  CrawlerParams p;
  p.suckers = 5;
  Crawler frozen(p), greedy(p);
  l.train(frozen, rng, 500);
  EXPECT_EQ(table_values(l), before);
  std::vector<std::uint32_t> s(5);
  std::vector<std::uint8_t> adhesion(5);
  for (int step = 0; step < 500; ++step) {
    a->observe(greedy.spring_bits(), s);
    for (size_t k = 0; k < 5; ++k) adhesion[k] = static_cast<std::uint8_t>(l.tables()[k].greedy(s[k]));
    greedy.step(adhesion);
  }
  EXPECT_TRUE(std::equal(frozen.positions().begin(), frozen.positions().end(), greedy.positions().begin()))
      << "epsilon 0: every action greedy";
  // The same frozen tables with their own epsilon 1 explore, and still learn nothing.
  for (int k = 0; k < 5; ++k) l.freeze(k, 1.0);
  Crawler exploring(p);
  l.train(exploring, rng, 500);
  EXPECT_FALSE(std::equal(exploring.positions().begin(), exploring.positions().end(), greedy.positions().begin()));
  EXPECT_EQ(table_values(l), before);
}

TEST(TrainParams, InitDefaultsToSharedAndCentralRoundsToThreeDecimals) {
  TrainParams p;
  EXPECT_EQ(p.init, QInit::shared);
  p.arch = ArchKind::distributed;
  EXPECT_EQ(resolve(p).plateau.decimals, 2);
  p.arch = ArchKind::central;
  EXPECT_EQ(resolve(p).plateau.threshold, 0.005);
  EXPECT_EQ(resolve(p).plateau.decimals, 3);
  p.plateau.decimals = 4;  // a given value is kept
  EXPECT_EQ(resolve(p).plateau.decimals, 4);
  EXPECT_EQ(threshold_decimals(0.01), 2);
  EXPECT_EQ(threshold_decimals(0.005), 3);
  EXPECT_EQ(threshold_decimals(0.02), 2);
  EXPECT_EQ(threshold_decimals(0.25), 2);
  EXPECT_EQ(threshold_decimals(1e-9), 9);
  EXPECT_EQ(threshold_decimals(2), 0);
}

TEST(TrainParams, CentralAt16IsCheckedForWhatItHoldsNotForItsDenseSize) {
  TrainParams p;
  p.arch = ArchKind::central;
  p.crawler.suckers = 16;
  // Dense, 2^15 x 2^16 entries would be 17.5 GB; keyed, the table holds its visited rows.
  EXPECT_NEAR(table_memory_bytes(resolve(p).spec()), 17.5e9, 0.05e9);
  EXPECT_TRUE(validate(resolve(p)).empty()) << validate(resolve(p)).message;
  // The least it holds: one row (535 KB) and 11 bytes per state (360 KB).
  EXPECT_DOUBLE_EQ(table_memory_floor_bytes(resolve(p).spec()), q_table_bytes(1, 1u << 16) + (1u << 15) * kQTableBytesPerKeyedState);
  p.max_table_gb = 0.0005;
  const FieldError err = validate(resolve(p));
  EXPECT_EQ(err.field, "max_table_gb") << err.message;
  EXPECT_NE(err.message.find("at least"), std::string::npos) << err.message;
  // Dense tables (two actions) count every row.
  p.arch = ArchKind::hive;
  EXPECT_EQ(table_memory_floor_bytes(resolve(p).spec()), table_memory_bytes(resolve(p).spec()));
  p.arch = ArchKind::central;
  p.crawler.suckers = 17;
  p.max_table_gb = 8;
  EXPECT_EQ(validate(resolve(p)).field, "suckers");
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
