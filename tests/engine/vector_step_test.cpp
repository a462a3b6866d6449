// The AVX-512 step (engine/crawler_simd.cpp) is, bit for bit, the scalar pass, in every open
// variant and at every number of registers; and the byte words it meets the policy through.
#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

#include "engine/byte_words.h"
#include "engine/crawler.h"
#include "engine/random.h"
#include "tests/engine/built_crawler.h"

namespace crawlerlab {
namespace {

// Compares everything a step leaves behind, exactly.
void expect_same_state(const Crawler& a, const Crawler& b, int step) {
  const int ns = a.suckers();
  for (int i = 0; i < ns; ++i) {
    ASSERT_EQ(a.positions()[i], b.positions()[i]) << "sucker " << i << " step " << step;
    ASSERT_EQ(a.velocities()[i], b.velocities()[i]) << "sucker " << i << " step " << step;
    ASSERT_EQ(a.adhesion()[i], b.adhesion()[i]) << "sucker " << i << " step " << step;
  }
  for (int k = 0; k < a.springs(); ++k) {
    ASSERT_EQ(a.spring_bits()[k], b.spring_bits()[k]) << "spring " << k << " step " << step;
    ASSERT_EQ(a.tension(k), b.tension(k)) << "spring " << k << " step " << step;
    ASSERT_EQ(a.rest_lengths()[k], b.rest_lengths()[k]) << "spring " << k << " step " << step;
  }
  ASSERT_EQ(a.center_of_mass(), b.center_of_mass()) << "step " << step;
  ASSERT_EQ(a.velocity(), b.velocity()) << "step " << step;
  ASSERT_EQ(a.time(), b.time()) << "step " << step;
}

// Steps a scalar and a vector crawler with the same random adhesion (bytes 0, 1, 2 and 255: the
// step reads any non-zero byte as adhere), every seventh step through step_choosing, so that
// the state the vector step leaves is the one the scalar pass reads.
void expect_vector_matches_scalar(const CrawlerParams& p, int steps) {
  Crawler scalar = built(p, false), vector = built(p, true);
  ASSERT_FALSE(scalar.vector_step());
  ASSERT_TRUE(vector.vector_step());
  Rng rng(7 + p.suckers);
  std::vector<std::uint8_t> a(static_cast<size_t>(p.suckers));
  constexpr std::uint8_t kBytes[4] = {0, 1, 2, 255};
  for (int s = 0; s < steps; ++s) {
    for (auto& b : a) b = rng.bit() ? kBytes[1 + rng.next() % 3] : 0;
    if (s % 7 == 6) {
      auto choose = [&](int i) { return static_cast<std::uint32_t>(a[i] != 0); };
      scalar.step_choosing(choose);
      vector.step_choosing(choose);
    } else {
      scalar.step(a);
      vector.step(a);
    }
    expect_same_state(scalar, vector, s);
  }
}

class VectorStep : public VectorStepTest {};

TEST_P(VectorStep, OverdampedIsTheScalarPass) {
  CrawlerParams p;
  p.suckers = GetParam();
  expect_vector_matches_scalar(p, 600);
}

TEST_P(VectorStep, DampedIsTheScalarPass) {
  CrawlerParams p;
  p.suckers = GetParam();
  p.mass = 0.7;
  expect_vector_matches_scalar(p, 600);
}

TEST_P(VectorStep, FiniteAdhesionStiffnessAndWaveAreTheScalarPass) {
  CrawlerParams p = finite_adhesion_crawler(GetParam());
  p.dt = 0.05;
  expect_vector_matches_scalar(p, 600);
}

TEST_P(VectorStep, RestoredStateStepsAsTheScalarPass) {
  CrawlerParams p;
  p.suckers = GetParam();
  Crawler scalar = built(p, false), vector = built(p, true);
  std::vector<double> x(static_cast<size_t>(p.suckers)), v(x.size());
  std::vector<std::uint8_t> bits(static_cast<size_t>(scalar.springs()));
  for (int i = 0; i < p.suckers; ++i) x[i] = 0.9 * i + 0.01 * (i % 3);
  for (auto& b : bits) b = static_cast<std::uint8_t>(&b - bits.data()) % 2;
  scalar.restore(x, v, bits, 3.3, 33);
  vector.restore(x, v, bits, 3.3, 33);
  std::vector<std::uint8_t> a(x.size());
  for (int s = 0; s < 100; ++s) {
    for (int i = 0; i < p.suckers; ++i) a[i] = (i + s) % 3 == 0;
    scalar.step(a);
    vector.step(a);
    expect_same_state(scalar, vector, s);
  }
}

// One, two, three, four and five registers, full and partial.
INSTANTIATE_TEST_SUITE_P(Suckers, VectorStep, ::testing::Values(2, 3, 5, 8, 9, 12, 16, 17, 24, 30, 33),
                         [](const auto& info) { return std::to_string(info.param); });

TEST(VectorStepChoice, OpenCrawlersTakeItWhereTheCpuHasItAndTheRingDoesNot) {
  CrawlerParams p;
  EXPECT_EQ(Crawler(p).vector_step(), Crawler::vector_step_available());
  p.periodic = true;
  EXPECT_FALSE(Crawler(p).vector_step());
  p.periodic = false;
  EXPECT_FALSE(built(p, false).vector_step());
  // The choice is the crawler's own: turning it off and on again restores it.
  Crawler c(p);
  c.use_vector_step(false);
  EXPECT_FALSE(c.vector_step());
  c.use_vector_step(true);
  EXPECT_EQ(c.vector_step(), Crawler::vector_step_available());
}

// The vector step's registers start on 64-byte lines (engine/aligned.h): positions,
// velocities and the rest lengths it loads and stores eight at a time.
TEST(VectorStepStorage, RegistersStartOnCacheLines) {
  for (int ns : {3, 12, 30}) {
    CrawlerParams p;
    p.suckers = ns;
    const Crawler c(p);
    const Crawler copy = c;
    for (const Crawler* k : {&c, &copy}) {
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(k->positions().data()) % 64, 0u) << ns;
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(k->velocities().data()) % 64, 0u) << ns;
      EXPECT_EQ(reinterpret_cast<std::uintptr_t>(k->rest_lengths().data()) % 64, 0u) << ns;
    }
  }
}

TEST(ByteWords, StoreThenLoadGivesTheBytesAndTouchesNoOther) {
  for (int n = 1; n <= 8; ++n) {
    std::uint8_t buf[10];
    for (auto& b : buf) b = 0xAA;
    const std::uint64_t w = 0x8877665544332211ull;
    store_bytes(buf + 1, n, w);
    EXPECT_EQ(buf[0], 0xAA) << n;
    EXPECT_EQ(buf[1 + n], 0xAA) << n;
    for (int i = 0; i < n; ++i) EXPECT_EQ(buf[1 + i], static_cast<std::uint8_t>(w >> (8 * i))) << n << " byte " << i;
    const std::uint64_t low = n == 8 ? w : w & ((1ull << (8 * n)) - 1);
    EXPECT_EQ(load_bytes(buf + 1, n), low) << n;
  }
}

}  // namespace
}  // namespace crawlerlab
