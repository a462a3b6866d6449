// Damped and finite-adhesion variants reduce to the overdamped crawler in their limits.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "engine/crawler.h"
#include "engine/random.h"

namespace crawlerlab {
namespace {

// Largest position difference between two crawlers driven by the same random adhesion.
double max_gap(CrawlerParams a, CrawlerParams b, int steps) {
  Crawler ca(a), cb(b);
  Rng rng(11);
  std::vector<std::uint8_t> adh(a.suckers);
  double gap = 0;
  for (int s = 0; s < steps; ++s) {
    for (auto& x : adh) x = rng.bit();
    ca.step(adh);
    cb.step(adh);
    for (int i = 0; i < a.suckers; ++i) gap = std::max(gap, std::abs(ca.positions()[i] - cb.positions()[i]));
  }
  return gap;
}

TEST(Damped, ConvergesToOverdampedAsMassVanishes) {
  CrawlerParams over;
  double previous = INFINITY;
  for (double m : {1e-1, 1e-2, 1e-3}) {
    CrawlerParams damped = over;
    damped.mass = m;
    const double gap = max_gap(over, damped, 3000);
    EXPECT_LT(gap, previous) << "m = " << m;  // the gap shrinks with the mass
    previous = gap;
  }
  EXPECT_LT(previous, 1e-10);  // m = 1e-3: exp(-100) of inertia left per step
}

TEST(Damped, HeavySuckersLagBehind) {
  CrawlerParams over, heavy;
  heavy.mass = 5.0;
  EXPECT_GT(max_gap(over, heavy, 1000), 1e-3);
}

TEST(Damped, AdheringSuckerHasZeroVelocity) {
  CrawlerParams p;
  p.mass = 0.5;
  Crawler c(p);
  c.idle_steps(50);
  std::vector<std::uint8_t> adh(p.suckers, 0);
  adh[4] = 1;
  const double x4 = c.positions()[4];
  c.step(adh);
  EXPECT_EQ(c.velocities()[4], 0.0);
  EXPECT_EQ(c.positions()[4], x4);
}

TEST(FiniteAdhesion, LargeEpsApproachesInfiniteAdhesion) {
  CrawlerParams inf, finite;
  finite.adhesion_eps = 1e9;
  EXPECT_LT(max_gap(inf, finite, 2000), 1e-6);
  finite.adhesion_eps = 1.0;
  EXPECT_GT(max_gap(inf, finite, 2000), 1e-3);
}

TEST(FiniteAdhesion, AdheringSuckerMovesAtReducedMobility) {
  CrawlerParams p;
  p.adhesion_eps = 1.0;
  Crawler free_c(p), stuck(p);
  free_c.idle_steps(30);
  stuck.idle_steps(30);
  std::vector<std::uint8_t> none(p.suckers, 0), one(p.suckers, 0);
  one[5] = 1;
  const double x5 = free_c.positions()[5];
  free_c.step(none);
  stuck.step(one);
  EXPECT_NEAR(stuck.positions()[5] - x5, 0.5 * (free_c.positions()[5] - x5), 1e-14);
}

}  // namespace
}  // namespace crawlerlab
