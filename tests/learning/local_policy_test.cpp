// LocalPolicy::act, eight suckers a word, gives each sucker its table's action for its named
// state (docs/model.md, "Local states and actions"), for any tables, bits and number of suckers.
#include <gtest/gtest.h>

#include <vector>

#include "engine/crawler.h"
#include "engine/local_state.h"
#include "engine/random.h"
#include "learning/local_policy.h"

namespace crawlerlab {
namespace {

void expect_act_is_the_named_state_lookup(int ns, bool periodic) {
  CrawlerParams p;
  p.suckers = ns;
  p.periodic = periodic;
  Rng rng(static_cast<std::uint64_t>(ns) * 2 + periodic);
  std::vector<StateActions> tables(static_cast<size_t>(ns));
  for (auto& t : tables)
    for (auto& a : t) a = rng.bit();
  LocalPolicy policy("random", tables);
  Crawler c(p);
  std::vector<double> x(static_cast<size_t>(ns)), v(x.size());
  for (int i = 0; i < ns; ++i) x[i] = i;
  std::vector<std::uint8_t> bits(static_cast<size_t>(c.springs())), adhesion(x.size());
  for (int round = 0; round < 50; ++round) {
    for (auto& b : bits) b = rng.bit();
    c.restore(x, v, bits, 0.0, 0);
    policy.act(c, rng, adhesion);
    for (int i = 0; i < ns; ++i)
      ASSERT_EQ(adhesion[i], tables[i][named_state(bits, ns, i, periodic)]) << "Ns " << ns << " sucker " << i;
  }
}

TEST(LocalPolicyAct, OpenCrawlerIsTheNamedStateLookup) {
  for (int ns : {2, 3, 4, 7, 8, 9, 15, 16, 17, 30, 33}) expect_act_is_the_named_state_lookup(ns, false);
}

TEST(LocalPolicyAct, RingIsTheNamedStateLookup) {
  for (int ns : {3, 4, 9, 12}) expect_act_is_the_named_state_lookup(ns, true);
}

// The words are built for the tables' own number of suckers: the bits after a step come from the
// engine (its padding byte under the head is 0), and act writes no byte past the span.
TEST(LocalPolicyAct, WritesOnlyTheSuckersAdhesion) {
  CrawlerParams p;
  p.suckers = 12;
  LocalPolicy policy("all", StateActions{1, 1, 1, 1, 1, 1, 1, 1}, 12);
  Crawler c(p);
  Rng rng(1);
  std::vector<std::uint8_t> buf(16, 7);
  policy.act(c, rng, std::span<std::uint8_t>(buf.data() + 2, 12));
  for (int i = 0; i < 12; ++i) EXPECT_EQ(buf[2 + i], 1);
  EXPECT_EQ(buf[0], 7);
  EXPECT_EQ(buf[1], 7);
  EXPECT_EQ(buf[14], 7);
  EXPECT_EQ(buf[15], 7);
}

}  // namespace
}  // namespace crawlerlab
