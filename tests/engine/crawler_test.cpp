// The overdamped crawler follows docs/model.md, "Overdamped dynamics", step by step.
#include "engine/crawler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "engine/random.h"

namespace crawlerlab {
namespace {

// A straightforward transcription of docs/model.md, "Overdamped dynamics", with direct sin calls.
struct ReferenceCrawler {
  explicit ReferenceCrawler(int ns) : ns(ns), x(ns) {
    x0 = 10.0 / ns;
    a = 0.25 * x0;
    kw = 2 * std::numbers::pi / ns;
    for (int i = 1; i < ns; ++i) x[i] = x[i - 1] + rest(i - 1, 0.0);
  }
  double rest(int k, double tt) const { return x0 + a * std::sin(0.1 * tt - kw * (k + 1)); }
  void step(const std::vector<std::uint8_t>& adh) {
    std::vector<double> tension(ns - 1);
    for (int k = 0; k < ns - 1; ++k) tension[k] = x[k + 1] - x[k] - rest(k, t);
    std::vector<double> nx = x;
    for (int i = 0; i < ns; ++i) {
      const double right = i < ns - 1 ? tension[i] : 0.0, left = i > 0 ? tension[i - 1] : 0.0;
      if (!adh[i]) nx[i] = x[i] + 0.1 * (right - left);
    }
    x = nx;
    bits.assign(ns - 1, 0);
    for (int k = 0; k < ns - 1; ++k) bits[k] = (x[k + 1] - x[k] - rest(k, t)) >= 0;
    t += 0.1;
  }
  int ns;
  double x0, a, kw, t = 0;
  std::vector<double> x;
  std::vector<std::uint8_t> bits;
};

TEST(Crawler, StartsWithSpringsAtRestLength) {
  CrawlerParams p;
  Crawler c(p);
  for (int k = 0; k < c.springs(); ++k) EXPECT_NEAR(c.tension(k), 0.0, 1e-15);
  EXPECT_EQ(c.time(), 0.0);
}

TEST(Crawler, FollowsTheModelStepByStep) {
  CrawlerParams p;
  Crawler c(p);
  ReferenceCrawler ref(p.suckers);
  Rng rng(7);
  std::vector<std::uint8_t> adh(p.suckers);
  for (int s = 0; s < 5000; ++s) {
    for (auto& a : adh) a = rng.bit();
    c.step(adh);
    ref.step(adh);
    for (int i = 0; i < p.suckers; ++i) ASSERT_NEAR(c.positions()[i], ref.x[i], 1e-9) << "step " << s;
    for (int k = 0; k < c.springs(); ++k) ASSERT_EQ(c.spring_bits()[k], ref.bits[k]) << "step " << s;
  }
  EXPECT_NEAR(c.time(), ref.t, 1e-9);
}

TEST(Crawler, AdheringSuckersDoNotMove) {
  CrawlerParams p;
  Crawler c(p);
  c.idle_steps(10);
  std::vector<std::uint8_t> adh(p.suckers, 0);
  adh[3] = 1;
  const double before = c.positions()[3];
  c.step(adh);
  EXPECT_EQ(c.positions()[3], before);
  EXPECT_NE(c.positions()[4], before);
}

TEST(Crawler, RewardIsVelocityWhenPositiveElseMinusOne) {
  CrawlerParams p;
  Crawler c(p);
  std::vector<std::uint8_t> all(p.suckers, 1);
  c.step(all);  // nothing moves: v == 0 gives -1
  EXPECT_EQ(c.velocity(), 0.0);
  EXPECT_EQ(c.reward(), -1.0);
  Rng rng(3);
  std::vector<std::uint8_t> adh(p.suckers);
  for (int s = 0; s < 200; ++s) {
    for (auto& a : adh) a = rng.bit();
    c.step(adh);
    if (c.velocity() > 0) EXPECT_EQ(c.reward(), c.velocity());
    else EXPECT_EQ(c.reward(), -1.0);
  }
}

TEST(Crawler, RejectsBadParameters) {
  CrawlerParams p;
  p.suckers = 1;
  EXPECT_THROW(Crawler{p}, std::invalid_argument);
  p = {};
  p.dt = -1;
  EXPECT_THROW(Crawler{p}, std::invalid_argument);
}

TEST(Crawler, LargeDtStopsWithNumericalInstability) {
  CrawlerParams p;
  p.dt = 2.0;
  Crawler c(p);
  EXPECT_THROW(c.idle_steps(100000), NumericalInstability);
}

}  // namespace
}  // namespace crawlerlab
