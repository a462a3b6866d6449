// A 64-bit FNV-1a hash of trajectory states, for determinism tests (Box2D style).
#pragma once

#include <cstdint>
#include <cstring>

#include "engine/crawler.h"

namespace crawlerlab {

class TrajectoryHash {
 public:
  // Mixes the crawler's positions, spring bits and adhesion into the hash.
  void add(const Crawler& c) {
    for (double x : c.positions()) {
      std::uint64_t b;
      std::memcpy(&b, &x, sizeof b);
      mix(b);
    }
    for (auto bit : c.spring_bits()) mix(bit);
    for (auto a : c.adhesion()) mix(a);
  }
  // Mixes the bits of one double into the hash.
  void add_bits(double x) {
    std::uint64_t b;
    std::memcpy(&b, &x, sizeof b);
    mix(b);
  }
  // The hash so far.
  std::uint64_t value() const { return h_; }

 private:
  void mix(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (v >> (8 * i)) & 0xff;
      h_ *= 0x100000001B3ull;
    }
  }
  std::uint64_t h_ = 0xCBF29CE484222325ull;
};

}  // namespace crawlerlab
