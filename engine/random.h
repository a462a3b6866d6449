// A small, fast, platform-independent random generator (xoshiro256**, seeded by splitmix64).
// The standard library's distributions differ between implementations; ours do not, so a seed
// gives the same bytes everywhere.
#pragma once

#include <cstdint>
#include <string_view>

namespace crawlerlab {

// Returns the next value of a splitmix64 sequence (used for seeding and for deriving seeds).
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// Returns a seed for sub-stream `index` of `base`, so that parallel runs stay independent.
inline std::uint64_t derive_seed(std::uint64_t base, std::uint64_t index) {
  std::uint64_t s = base ^ (0xD1B54A32D192ED03ull * (index + 1));
  return splitmix64(s);
}

// Returns the 64-bit FNV-1a hash of s: a key of a text that is the same on every platform (the
// seed of a run's point, a configuration's digest).
inline std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char c : s) h = (h ^ c) * 0x100000001B3ull;
  return h;
}

// xoshiro256**: 256 bits of state, period 2^256 - 1.
class Rng {
 public:
  // Seeds the generator; equal seeds give equal sequences.
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  // Restarts the sequence from `seed`.
  void reseed(std::uint64_t seed) {
    for (auto& w : s_) w = splitmix64(seed);
  }

  // Returns 64 random bits.
  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Returns a double uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Returns an integer uniform in [0, n) (n >= 1), by a 128-bit multiply.
  std::uint64_t below(std::uint64_t n) {
    __extension__ using u128 = unsigned __int128;
    return static_cast<std::uint64_t>((static_cast<u128>(next()) * n) >> 64);
  }

  // Returns 0 or 1 with probability 1/2 each.
  std::uint8_t bit() { return static_cast<std::uint8_t>(next() >> 63); }

  // Returns true with probability p.
  bool chance(double p) { return uniform() < p; }

  // The raw state, for checkpoints.
  const std::uint64_t* state() const { return s_; }
  // Restores a state saved with state().
  void set_state(const std::uint64_t* s) { for (int i = 0; i < 4; ++i) s_[i] = s[i]; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace crawlerlab
