// CrawlerLanes: every lane is, bit for bit, the Crawler it stands for, in every variant.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/crawler.h"
#include "engine/crawler_lanes.h"
#include "engine/random.h"

namespace crawlerlab {
namespace {

constexpr int L = CrawlerLanes::kLanes;

// Steps eight Crawlers and one CrawlerLanes with the same random adhesion (a different
// stream per lane) and compares positions, bits, CM and velocity exactly after every step, the
// lanes stepping `width` doubles a register.
void expect_width_matches_crawlers(const CrawlerParams& p, int steps, int width) {
  std::vector<Crawler> one;
  for (int l = 0; l < L; ++l) one.emplace_back(p);
  CrawlerLanes lanes(p);
  ASSERT_EQ(lanes.simd_width(), CrawlerLanes::simd_widths().front()) << "the lanes do not step with the widest registers";
  lanes.use_simd_width(width);
  ASSERT_EQ(lanes.simd_width(), width);
  std::vector<Rng> rng;
  for (int l = 0; l < L; ++l) rng.emplace_back(100 + l);
  const int ns = p.suckers;
  std::vector<std::uint8_t> a(static_cast<size_t>(ns));
  std::vector<std::int64_t> batch(static_cast<size_t>(ns * L));
  for (int s = 0; s < steps; ++s) {
    for (int l = 0; l < L; ++l) {
      // Lane 0 idles throughout; the others adhere at random, each at its own rate.
      for (int i = 0; i < ns; ++i) a[i] = l > 0 && rng[l].next() % (l + 1) == 0;
      for (int i = 0; i < ns; ++i) batch[i * L + l] = a[i];
      one[l].step(a);
    }
    lanes.step(batch.data());
    for (int l = 0; l < L; ++l) {
      for (int i = 0; i < ns; ++i)
        ASSERT_EQ(lanes.position(l, i), one[l].positions()[i]) << "lane " << l << " sucker " << i << " step " << s;
      for (int k = 0; k < one[l].springs(); ++k)
        ASSERT_EQ(lanes.spring_bits()[k * L + l], one[l].spring_bits()[k]) << "lane " << l << " spring " << k;
      ASSERT_EQ(lanes.center_of_mass(l), one[l].center_of_mass()) << "lane " << l << " step " << s;
      ASSERT_EQ(lanes.velocity(l), one[l].velocity()) << "lane " << l << " step " << s;
    }
  }
  EXPECT_EQ(lanes.time(), one[0].time());
  EXPECT_EQ(lanes.step_count(), one[0].step_count());
}

// The same with every vector width this build and CPU run (each its own code).
void expect_lanes_match_crawlers(const CrawlerParams& p, int steps) {
  const std::vector<int> widths = CrawlerLanes::simd_widths();
  ASSERT_FALSE(widths.empty());
  for (int w : widths) {
    SCOPED_TRACE("vector width " + std::to_string(w));
    expect_width_matches_crawlers(p, steps, w);
  }
}

TEST(CrawlerLanes, OverdampedLanesAreTheCrawlers) {
  CrawlerParams p;
  p.suckers = 12;
  expect_lanes_match_crawlers(p, 700);  // past the CPG's resynchronisation at 256 steps
}

TEST(CrawlerLanes, FewSuckersAndAnotherWavelength) {
  CrawlerParams p;
  p.suckers = 3;
  expect_lanes_match_crawlers(p, 300);
  p.suckers = 12;
  p.wavelength = 6;
  expect_lanes_match_crawlers(p, 300);
}

TEST(CrawlerLanes, DampedLanesAreTheCrawlers) {
  CrawlerParams p;
  p.suckers = 7;
  p.mass = 0.5;
  expect_lanes_match_crawlers(p, 400);
}

TEST(CrawlerLanes, FiniteAdhesionLanesAreTheCrawlers) {
  CrawlerParams p;
  p.suckers = 6;
  p.adhesion_eps = 1.0;
  expect_lanes_match_crawlers(p, 400);
  p.mass = 0.2;
  expect_lanes_match_crawlers(p, 400);
}

TEST(CrawlerLanes, PeriodicLanesAreTheCrawlers) {
  CrawlerParams p;
  p.suckers = 12;
  p.periodic = true;
  p.wavelength = 4;
  expect_lanes_match_crawlers(p, 400);
}

TEST(CrawlerLanes, ResetAndIdleStepsMatchTheCrawler) {
  CrawlerParams p;
  p.suckers = 5;
  CrawlerLanes lanes(p);
  std::vector<std::int64_t> all(static_cast<size_t>(p.suckers * L), 1);
  lanes.step(all.data());
  lanes.reset();
  lanes.idle_steps(1000);
  Crawler c(p);
  c.idle_steps(1000);
  for (int l = 0; l < L; ++l) EXPECT_EQ(lanes.center_of_mass(l), c.center_of_mass());
  EXPECT_EQ(lanes.position(3, 4), c.positions()[4]);
}

TEST(CrawlerLanes, InstabilityIsReportedAsByTheCrawler) {
  CrawlerParams p;
  p.dt = 10;
  CrawlerLanes lanes(p);
  EXPECT_THROW(lanes.idle_steps(2000), NumericalInstability);
}

TEST(CrawlerLanes, OnlyARunnableWidthCanBeChosen) {
  const std::vector<int> widths = CrawlerLanes::simd_widths();
  EXPECT_EQ(widths.back(), 2) << "two doubles a register (SSE2, the x86-64 baseline) runs everywhere";
#ifndef CRAWLERLAB_SIMD
  EXPECT_EQ(widths.size(), 1u) << "a build without CRAWLERLAB_SIMD has only the baseline";
#endif
  CrawlerLanes lanes{CrawlerParams{}};
  EXPECT_THROW(lanes.use_simd_width(3), std::invalid_argument);
  EXPECT_EQ(lanes.simd_width(), widths.front());
  // The width is the lanes' own: another's choice does not change it.
  CrawlerLanes other{CrawlerParams{}};
  other.use_simd_width(widths.back());
  EXPECT_EQ(lanes.simd_width(), widths.front());
}

TEST(CrawlerLanes, BadParametersAreRefused) {
  CrawlerParams p;
  p.suckers = 0;
  EXPECT_THROW(CrawlerLanes{p}, std::invalid_argument);
}

}  // namespace
}  // namespace crawlerlab
