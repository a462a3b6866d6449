// Local states of a sucker: the bits of its two neighbouring springs, named as in docs/model.md
// ("Local states and actions") by the direction in which each spring pushes or pulls the sucker.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace crawlerlab {

// Index of a named local state, 0..7: inner states first, then tail, then head. This is also
// the row order of the hive's shared 8x2 table.
enum NamedState : int {
  kInnerPushPush = 0,  // ->|<-  left compressed, right compressed
  kInnerPushPull = 1,  // ->|->  left compressed, right elongated
  kInnerPullPush = 2,  // <-|<-  left elongated,  right compressed
  kInnerPullPull = 3,  // <-|->  left elongated,  right elongated
  kTailPush = 4,       // base|<-
  kTailPull = 5,       // base|->
  kHeadPush = 6,       // ->|tip
  kHeadPull = 7,       // <-|tip
};
inline constexpr int kNamedStates = 8;

// Returns the display name of a named state, e.g. "<-|<-".
inline std::string_view named_state_name(int s) {
  static constexpr std::array<std::string_view, kNamedStates> names = {
      "->|<-", "->|->", "<-|<-", "<-|->", "base|<-", "base|->", "->|tip", "<-|tip"};
  return names[static_cast<size_t>(s)];
}

// Returns the named state with display name `name`, if any.
inline std::optional<int> named_state_from_name(std::string_view name) {
  for (int s = 0; s < kNamedStates; ++s)
    if (named_state_name(s) == name) return s;
  return std::nullopt;
}

// The observation map, written once over an integer lane type W (one sucker's state, or a word
// of them: bytes of 0/1 bits, or a vector lane per crawler), for every architecture whose agents
// are suckers. An inner sucker's state from the bits of its left and right springs.
template <class W>
[[gnu::always_inline]] constexpr W inner_state(W left_bit, W right_bit) {
  return (left_bit << 1) | right_bit;
}
// An end sucker's state: the first of its two rows (kTailPush, kHeadPush, or a table's own
// rows) plus the bit of its one spring (the tail's right, the head's left).
template <class W>
[[gnu::always_inline]] constexpr W end_state(W first_row, W bit) {
  return first_row + bit;
}

// Returns the named state of sucker i given the spring bits (ring = periodic crawler, where
// sucker 0's left spring is the last one and every sucker is inner).
inline int named_state(std::span<const std::uint8_t> bits, int suckers, int i, bool ring = false) {
  if (ring) {
    const int left = bits[static_cast<size_t>((i + suckers - 1) % suckers)];
    return inner_state<int>(left, bits[static_cast<size_t>(i)]);
  }
  if (i == 0) return end_state<int>(kTailPush, bits[0]);
  if (i == suckers - 1) return end_state<int>(kHeadPush, bits[static_cast<size_t>(i - 1)]);
  return inner_state<int>(bits[static_cast<size_t>(i - 1)], bits[static_cast<size_t>(i)]);
}

}  // namespace crawlerlab
