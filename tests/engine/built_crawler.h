// Tests' helpers for comparing the vector step with the scalar pass.
#pragma once

#include <gtest/gtest.h>

#include "engine/crawler.h"

namespace crawlerlab {

// Builds a crawler with the vector step on or off (the choice is made at construction), and
// leaves it on for crawlers built after.
inline Crawler built(const CrawlerParams& p, bool vector) {
  Crawler::enable_vector_step(vector);
  Crawler c(p);
  Crawler::enable_vector_step(true);
  return c;
}

// A crawler of `suckers` with finite adhesion, a stiffer spring and a shorter wave than the
// defaults: the variant whose parameters enter every term of the step.
inline CrawlerParams finite_adhesion_crawler(int suckers) {
  CrawlerParams p;
  p.suckers = suckers;
  p.adhesion_eps = 3.0;
  p.kappa = 1.3;
  p.wavelength = 4;
  return p;
}

// A test parametrised by the number of suckers, skipped where the CPU has no AVX-512 step.
class VectorStepTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    if (!Crawler::vector_step_available()) GTEST_SKIP() << "this CPU has no AVX-512";
  }
};

}  // namespace crawlerlab
