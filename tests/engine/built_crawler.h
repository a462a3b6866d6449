// Tests' helpers for comparing the vector step with the scalar pass.
#pragma once

#include <gtest/gtest.h>

#include "engine/crawler.h"

namespace crawlerlab {

// Builds a crawler with the vector step on (where it can run) or off.
inline Crawler built(const CrawlerParams& p, bool vector) {
  Crawler c(p);
  c.use_vector_step(vector);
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

// Why a test of the vector step cannot run here: this build has no AVX-512 step, or this CPU
// cannot run it; "" where it can.
inline const char* no_vector_step_reason() {
#ifndef CRAWLERLAB_SIMD
  return "this build has no AVX-512 step (CRAWLERLAB_SIMD off, or not x86-64)";
#else
  return Crawler::vector_step_available() ? "" : "this CPU has no AVX-512";
#endif
}

// A test parametrised by the number of suckers, skipped where there is no AVX-512 step.
class VectorStepTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    if (!Crawler::vector_step_available()) GTEST_SKIP() << no_vector_step_reason();
  }
};

}  // namespace crawlerlab
