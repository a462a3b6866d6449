// The Q-learning rule, written once over a lane type V (a double: one agent; an AVX-512
// register: eight agents, learning/q_learner_avx512.cpp), so that every training loop and the
// Q table update with the same operations in the same order (docs/model.md, "Learning").
#pragma once

namespace crawlerlab {

// Exploration draws (docs/model.md, "Q-learning"). A control centre takes one 64-bit draw a
// step: its top kWideExploreBits bits decide exploration (epsilon resolved to 2^-48), its low
// 16 bits give the uniform random action (A is a power of two <= 2^16). A two-action agent
// takes half a draw: the top kHalfExploreBits bits of the half decide, its lowest bit is the action.
constexpr int kWideExploreBits = 48, kHalfExploreBits = 31;

// The target r + gamma max_a' Q(s', a') of an update, from the best value of the next row.
template <class V>
[[gnu::always_inline]] inline V q_target(V reward, V gamma, V next_max) {
  return reward + gamma * next_max;
}
// The updated value Q(s, a) + alpha (target - Q(s, a)).
template <class V>
[[gnu::always_inline]] inline V q_updated(V q, V alpha, V target) {
  return q + alpha * (target - q);
}
// The best value of a two-action row: q1 only when q0 < q1 (so q0 on ties), as std::max(q0, q1).
template <class V>
[[gnu::always_inline]] inline V row_max(V q0, V q1) {
  return q0 < q1 ? q1 : q0;
}
// The greedy action of a two-action row, 1 when q1 > q0 (ties to action 0); for a vector V a
// mask of the agents whose greedy action is 1.
template <class V>
[[gnu::always_inline]] inline auto greedy_is_one(V q0, V q1) {
  return q1 > q0;
}

// Epsilon-greedy over a two-action agent's draw (or a word of agents' draws, bit by bit): an
// exploring agent takes its random action, the others their greedy one. All three are masks
// or 0/1 bits; masks, not a conditional, which compilers turn into a branch on the draw,
// mispredicted at every exploring step.
template <class W>
[[gnu::always_inline]] inline W epsilon_greedy(W explore, W random, W greedy) {
  return (explore & random) | (~explore & greedy);
}

}  // namespace crawlerlab
