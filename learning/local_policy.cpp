#include "learning/local_policy.h"

#include <algorithm>
#include <cstring>

#include "engine/byte_words.h"

namespace crawlerlab {

LocalPolicy::LocalPolicy(std::string name, const StateActions& shared, int suckers)
    : name_(std::move(name)), tables_(static_cast<size_t>(suckers), shared) {
  build_words();
}

LocalPolicy::LocalPolicy(std::string name, std::vector<StateActions> per_sucker)
    : name_(std::move(name)), tables_(std::move(per_sucker)) {
  build_words();
}

void LocalPolicy::build_words() {
  const int ns = suckers();
  words_.assign(static_cast<size_t>((ns + 7) / 8), {});
  for (int i = 0; i < ns; ++i) {
    const StateActions& t = tables_[static_cast<size_t>(i)];
    for (int s = 0; s < 4; ++s) {
      const int left = s >> 1, right = s & 1;
      const int named = i == 0 ? kTailPush + right : i == ns - 1 ? kHeadPush + left : s;
      words_[static_cast<size_t>(i / 8)][static_cast<size_t>(s)] |= static_cast<std::uint64_t>(t[static_cast<size_t>(named)] != 0)
                                                                    << (8 * (i % 8));
    }
  }
}

void LocalPolicy::act(const Crawler& c, Rng&, std::span<std::uint8_t> adhesion) {
  const auto bits = c.spring_bits();
  const int ns = c.suckers();
  if (c.params().periodic) {
    for (int i = 0; i < ns; ++i) adhesion[i] = tables_[static_cast<size_t>(i)][named_state(bits, ns, i, true)];
    return;
  }
  // The open crawler: eight suckers a word, each byte's state picked by bitwise selection. The
  // words are loaded as the engine stored them, and stored as its vector step loads them.
  constexpr std::uint64_t kOnes = 0x0101010101010101ull;
  const std::uint8_t* b = c.spring_bit_words();
  std::uint64_t right_before = 0;
  for (int k = 0; 8 * k < ns; ++k) {
    std::uint64_t right;
    std::memcpy(&right, b + 8 * k, 8);
    const std::uint64_t left = right << 8 | right_before >> 56;
    const std::uint64_t nl = left ^ kOnes, nr = right ^ kOnes;
    const auto& w = words_[static_cast<size_t>(k)];
    const std::uint64_t a = (nl & nr & w[0]) | (nl & right & w[1]) | (left & nr & w[2]) | (left & right & w[3]);
    store_bytes(adhesion.data() + 8 * k, std::min(8, ns - 8 * k), a);
    right_before = right;
  }
}

void LocalPolicy::play(Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion, long long n) {
  // Beyond one register of suckers, act's words and the vector step beat the scalar pass with
  // the choices inside (BM_SimulateStep); within one register the scalar pass is faster.
  if (c.vector_step() && c.suckers() > 8) {
    for (long long s = 0; s < n; ++s) {
      LocalPolicy::act(c, rng, adhesion);
      c.step(adhesion);
    }
    return;
  }
  // choose(i) runs before sucker i moves, and the pass observes spring i - 1 only after that,
  // so springs i - 1 and i still hold the last step's bits: the observation act() would see.
  const std::uint8_t* b = c.spring_bits().data();
  const StateActions* t = tables_.data();
  const int ns = c.suckers();
  if (c.params().periodic) {
    const auto bits = c.spring_bits();
    for (long long s = 0; s < n; ++s)
      c.step_choosing([&](int i) -> std::uint32_t { return t[i][named_state(bits, ns, i, true)]; });
    return;
  }
  for (long long s = 0; s < n; ++s)
    c.step_choosing([&](int i) -> std::uint32_t {
      if (i == 0) return t[0][kTailPush + b[0]];
      if (i == ns - 1) return t[ns - 1][kHeadPush + b[ns - 2]];
      return t[i][(b[i - 1] << 1) | b[i]];
    });
}

bool LocalPolicy::shared() const {
  return std::all_of(tables_.begin(), tables_.end(), [&](const StateActions& t) { return t == tables_[0]; });
}

}  // namespace crawlerlab
