// The plateau detector on synthetic curves of G: a flat curve converges, a rising one does not,
// noise within the tolerance converges, and the test never runs before its start episode.
#include <gtest/gtest.h>

#include <vector>

#include "engine/random.h"
#include "learning/plateau.h"
#include "learning/schedule.h"

namespace crawlerlab {
namespace {

std::vector<double> curve(int n, double (*f)(int)) {
  std::vector<double> g;
  for (int e = 1; e <= n; ++e) g.push_back(f(e));
  return g;
}

TEST(Plateau, FlatCurveIsAPlateauFromTheStartEpisode) {
  const auto g = curve(1000, [](int) { return 5.0; });
  PlateauParams p;
  EXPECT_EQ(plateau_distance(g, p), 0.0);
  EXPECT_TRUE(at_plateau(g, p));
  EXPECT_FALSE(at_plateau(std::span(g).first(999), p));  // before episode 1000: never
}

TEST(Plateau, RisingCurveIsNotAPlateau) {
  // +0.02 per episode on a level of ~10-30: the windows differ by ~2/20 = 10 %.
  const auto g = curve(1200, [](int e) { return 10.0 + 0.02 * e; });
  EXPECT_FALSE(at_plateau(g, PlateauParams{}));
  EXPECT_NEAR(plateau_distance(g, PlateauParams{}), 0.06, 1e-12);
}

TEST(Plateau, SlowSlopeRoundsToTheThreshold) {
  // Mean of the last 100 is 100 + 0.01 * 1150.5, previous 100 lower by 1: d = 1/111.5 = 0.009 -> 0.01.
  const auto g = curve(1200, [](int e) { return 100.0 + 0.01 * e; });
  PlateauParams p;
  EXPECT_EQ(plateau_distance(g, p), 0.01);
  EXPECT_TRUE(at_plateau(g, p));
  p.threshold = 0.005;  // central: 0.01 is too much
  EXPECT_FALSE(at_plateau(g, p));
}

TEST(Plateau, NoiseAroundALevelIsAPlateauButAStepIsNot) {
  Rng rng(5);
  std::vector<double> g;
  for (int e = 1; e <= 1100; ++e) g.push_back(10.0 + 0.5 * (rng.uniform() - 0.5));
  EXPECT_TRUE(at_plateau(g, PlateauParams{}));
  for (int e = 0; e < 100; ++e) g.push_back(11.0 + 0.5 * (rng.uniform() - 0.5));  // a jump of 10 %
  EXPECT_FALSE(at_plateau(g, PlateauParams{}));
}

TEST(Schedule, LinearFromStartToEndThenConstant) {
  const LinearSchedule s{0.9, 0.001, 1000};
  EXPECT_EQ(s.at(1), 0.9);
  EXPECT_EQ(s.at(1000), 0.001);
  EXPECT_EQ(s.at(1400), 0.001);
  EXPECT_NEAR(s.at(500), 0.9 + (0.001 - 0.9) * 499.0 / 999.0, 1e-15);
}

}  // namespace
}  // namespace crawlerlab
