// Up to eight bytes (one per sucker or spring) as one little-endian word.
//
// Written and read with the same accesses for a given count, so that each load finds the one
// store it reads in the store buffer (store-to-load forwarding): a load that covers parts of two
// stores, or of bytes stored one by one, waits about 20 cycles until they reach the cache (a
// measured stall on Zen 5). The policy's actions and the vector step's adhesion meet this way.
#pragma once

#include <cstdint>
#include <cstring>

namespace crawlerlab {

// Eight bytes of 1: a bit deposit (_pdep_u64(mask, kByteOnes)) spreads eight mask bits to the
// eight bytes of a word.
constexpr std::uint64_t kByteOnes = 0x0101010101010101ull;

// Returns bytes p[0..n) (1 <= n <= 8) as a word, byte i in bits 8i..8i+7, the rest zero: one
// access of 8 bytes, or of 4, 2 and 1 bytes as n has them, none overlapping another.
inline std::uint64_t load_bytes(const std::uint8_t* p, int n) {
  if (n == 8) {
    std::uint64_t w;
    std::memcpy(&w, p, 8);
    return w;
  }
  std::uint64_t w = 0;
  int at = 0;
  if (n & 4) {
    std::uint32_t part;
    std::memcpy(&part, p, 4);
    w = part;
    at = 4;
  }
  if (n & 2) {
    std::uint16_t part;
    std::memcpy(&part, p + at, 2);
    w |= static_cast<std::uint64_t>(part) << (8 * at);
    at += 2;
  }
  if (n & 1) w |= static_cast<std::uint64_t>(p[at]) << (8 * at);
  return w;
}

// Stores the low n bytes of w at p[0..n) (1 <= n <= 8) with the accesses load_bytes(p, n) makes.
inline void store_bytes(std::uint8_t* p, int n, std::uint64_t w) {
  if (n == 8) {
    std::memcpy(p, &w, 8);
    return;
  }
  int at = 0;
  if (n & 4) {
    const auto part = static_cast<std::uint32_t>(w);
    std::memcpy(p, &part, 4);
    at = 4;
  }
  if (n & 2) {
    const auto part = static_cast<std::uint16_t>(w >> (8 * at));
    std::memcpy(p + at, &part, 2);
    at += 2;
  }
  if (n & 1) p[at] = static_cast<std::uint8_t>(w >> (8 * at));
}

}  // namespace crawlerlab
