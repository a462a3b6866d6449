// Failure injection replaces exactly the chosen suckers' actions with random bits.
#include "engine/failures.h"

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

namespace crawlerlab {
namespace {

TEST(Failures, RandomCountFailsExactlyThatManyDistinctSuckers) {
  FailureInjector inj({.random_count = 3, .persistent = {}}, 12);
  Rng rng(5);
  std::vector<int> hits(12, 0);
  for (int s = 0; s < 3000; ++s) {
    std::vector<std::uint8_t> adh(12, 0);
    inj.apply(adh, rng);
    const auto f = inj.failing();
    EXPECT_EQ(std::accumulate(f.begin(), f.end(), 0), 3);
    for (int i = 0; i < 12; ++i) {
      hits[i] += f[i];
      if (!f[i]) {
        EXPECT_EQ(adh[i], 0);  // healthy suckers keep their action
      }
    }
  }
  for (int i = 0; i < 12; ++i) EXPECT_NEAR(hits[i], 750, 120) << i;  // uniform over suckers
}

TEST(Failures, PersistentSuckerPlaysRandomActions) {
  FailureInjector inj({.random_count = 0, .persistent = {11}}, 12);
  Rng rng(9);
  int adhered = 0;
  for (int s = 0; s < 2000; ++s) {
    std::vector<std::uint8_t> adh(12, 1);
    inj.apply(adh, rng);
    EXPECT_EQ(inj.failing()[11], 1);
    EXPECT_EQ(inj.failing()[0], 0);
    EXPECT_EQ(adh[0], 1);
    adhered += adh[11];
  }
  EXPECT_NEAR(adhered, 1000, 120);
}

TEST(Failures, ValidationNamesTheProblem) {
  EXPECT_TRUE(validate(FailureSpec{.random_count = 12, .persistent = {}}, 12).empty());
  EXPECT_FALSE(validate(FailureSpec{.random_count = 13, .persistent = {}}, 12).empty());
  EXPECT_FALSE(validate(FailureSpec{.random_count = 0, .persistent = {12}}, 12).empty());
}

}  // namespace
}  // namespace crawlerlab
