#include "learning/q_table.h"

#include <stdexcept>

namespace crawlerlab {

QTable::QTable(std::uint32_t states, std::uint32_t actions)
    : states_(states), actions_(actions) {
  if (states == 0 || actions == 0 || (actions & (actions - 1)) != 0 || actions > kQTableMaxActions)
    throw std::invalid_argument("QTable: actions must be a power of two in 1..65536 and states >= 1");
  q_.assign(static_cast<std::size_t>(states) * actions, 0.0);
  tree_.assign(static_cast<std::size_t>(states) * actions, 0);
}

void QTable::build_row(std::size_t r) {
  if (actions_ <= 2) return;
  const double* q = q_.data() + r;
  std::uint16_t* t = tree_.data() + r;
  for (std::uint32_t node = actions_ - 1; node >= 1; --node) {
    const std::uint32_t l = 2 * node, rr = l + 1;
    const std::uint32_t wl = l >= actions_ ? l - actions_ : t[l];
    const std::uint32_t wr = rr >= actions_ ? rr - actions_ : t[rr];
    t[node] = static_cast<std::uint16_t>(q[wl] >= q[wr] ? wl : wr);
  }
}

void QTable::randomize(Rng& rng) {
  for (double& v : q_) v = rng.uniform();
  for (std::uint32_t s = 0; s < states_; ++s) build_row(row(s));
}

void QTable::assign(std::span<const double> values) {
  if (values.size() != q_.size()) throw std::invalid_argument("QTable::assign: wrong number of values");
  std::copy(values.begin(), values.end(), q_.begin());
  for (std::uint32_t s = 0; s < states_; ++s) build_row(row(s));
}

double QTable::mean_max() const {
  double sum = 0;
  for (std::uint32_t s = 0; s < states_; ++s) sum += max(s);
  return sum / states_;
}

}  // namespace crawlerlab
