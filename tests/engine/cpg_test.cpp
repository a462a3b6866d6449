// The rotated CPG phase stays within 1e-9 of direct sin evaluation over long runs.
#include "engine/cpg.h"

#include <gtest/gtest.h>

#include <cmath>

namespace crawlerlab {
namespace {

TEST(Cpg, RotationMatchesDirectSinOverLongRuns) {
  for (int ns : {5, 12, 30}) {
    CrawlerParams p;
    p.suckers = ns;
    Cpg cpg(p, ns - 1);
    double t = 0, worst = 0;
    for (int s = 0; s < 200000; ++s) {
      for (int k = 0; k < ns - 1; ++k) worst = std::max(worst, std::abs(cpg.rest_lengths()[k] - cpg.direct_rest_length(k, t)));
      t += p.dt;
      cpg.advance(t);
    }
    EXPECT_LT(worst, 1e-9) << "Ns = " << ns;
  }
}

TEST(Cpg, PhaseUsesKPlusOne) {
  CrawlerParams p;  // Ns = N = 12, x0 = 10/12, a = x0/4
  Cpg cpg(p, 11);
  const double x0 = 10.0 / 12, a = 0.25 * x0, kw = 2 * M_PI / 12;
  for (int k = 0; k < 11; ++k) EXPECT_NEAR(cpg.rest_lengths()[k], x0 + a * std::sin(-kw * (k + 1)), 1e-15);
}

}  // namespace
}  // namespace crawlerlab
