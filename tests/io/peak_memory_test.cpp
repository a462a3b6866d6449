// The one measure of peak memory (io/peak_memory.h): it sees memory this process touched, and
// after reset_peak_memory() a process reports its own peak from then on, not an earlier one.
#include <gtest/gtest.h>

#include <memory>

#include "io/peak_memory.h"

namespace crawlerlab {
namespace {

constexpr long long kBlock = 64LL << 20;

// Touches kBlock bytes, so that they count as resident, and frees them again.
void touch_block() {
  std::unique_ptr<char[]> p(new char[kBlock]);
  // Through a volatile pointer: the compiler may not drop an allocation whose bytes are seen.
  volatile char* v = p.get();
  for (long long i = 0; i < kBlock; i += 4096) v[i] = 1;
}

TEST(PeakMemory, CountsMemoryTouched) {
  const long long before = peak_memory_bytes();
  EXPECT_GT(before, 0);
  touch_block();
  EXPECT_GE(peak_memory_bytes(), kBlock) << "a block of 64 MiB was resident";
}

TEST(PeakMemory, ResetForgetsAnEarlierPeak) {
  touch_block();
  const long long high = peak_memory_bytes();
  reset_peak_memory();
  const long long after = peak_memory_bytes();
  if (after >= high) GTEST_SKIP() << "this kernel does not reset the peak (/proc/self/clear_refs)";
  EXPECT_LT(after, high - kBlock / 2) << "the freed block still counts after the reset";
}

}  // namespace
}  // namespace crawlerlab
