#include "learning/visits.h"

#include <cmath>
#include <string>
#include <unordered_set>

#include "engine/local_state.h"

namespace crawlerlab {

bool can_be_in_state(int suckers, int i, int s, bool ring) {
  if (ring) return s < kTailPush;
  if (s < kTailPush) return i > 0 && i < suckers - 1;
  return s < kHeadPush ? i == 0 : i == suckers - 1;
}

VisitMap visit_map(const Recorder& rec, bool ring) {
  const int ns = rec.suckers(), nk = rec.springs();
  VisitMap m;
  m.suckers = ns;
  std::vector<double> count(static_cast<size_t>(ns) * kNamedStates, 0.0), adhered(count.size(), 0.0);
  const auto& bits = rec.spring_bits();
  const auto& adh = rec.adhesion();
  const size_t n = rec.size();
  for (size_t t = 1; t < n; ++t) {
    std::span<const std::uint8_t> obs(bits.data() + (t - 1) * static_cast<size_t>(nk), static_cast<size_t>(nk));
    for (int i = 0; i < ns; ++i) {
      const size_t cell = static_cast<size_t>(i) * kNamedStates + static_cast<size_t>(named_state(obs, ns, i, ring));
      count[cell] += 1;
      adhered[cell] += adh[t * static_cast<size_t>(ns) + static_cast<size_t>(i)];
    }
  }
  const double steps = n > 1 ? static_cast<double>(n - 1) : 1.0;
  m.frequency.resize(count.size());
  m.adhesion_prob.resize(count.size());
  for (size_t c = 0; c < count.size(); ++c) {
    m.frequency[c] = count[c] / steps;
    m.adhesion_prob[c] = count[c] > 0 ? adhered[c] / count[c] : NAN;
  }
  return m;
}

std::size_t distinct_spring_words(const Recorder& rec) {
  const size_t nk = static_cast<size_t>(rec.springs());
  const auto& bits = rec.spring_bits();
  std::unordered_set<std::string> words;
  for (size_t t = 0; t < rec.size(); ++t)
    words.emplace(reinterpret_cast<const char*>(bits.data() + t * nk), nk);
  return words.size();
}

namespace {
// Compression onsets (bit 1 -> 0), as step indices, of each spring.
std::vector<std::vector<size_t>> compression_onsets(const Recorder& rec) {
  const size_t nk = static_cast<size_t>(rec.springs()), n = rec.size();
  const auto& bits = rec.spring_bits();
  std::vector<std::vector<size_t>> onsets(nk);
  for (size_t t = 1; t < n; ++t)
    for (size_t k = 0; k < nk; ++k)
      if (bits[(t - 1) * nk + k] == 1 && bits[t * nk + k] == 0) onsets[k].push_back(t);
  return onsets;
}
}  // namespace

double compression_band_velocity_in_time(const Recorder& rec, double dt, int wavelength) {
  if (rec.springs() < 1 || rec.size() < 3) return NAN;
  double total = 0;
  size_t intervals = 0;
  for (const auto& on : compression_onsets(rec))
    if (on.size() >= 2) {
      total += static_cast<double>(on.back() - on.front());
      intervals += on.size() - 1;
    }
  if (intervals == 0) return NAN;
  return wavelength / (total / static_cast<double>(intervals) * dt);
}

double compression_band_velocity(const Recorder& rec, double dt) {
  const size_t nk = static_cast<size_t>(rec.springs()), n = rec.size();
  if (nk < 2 || n < 3) return NAN;
  const std::vector<std::vector<size_t>> onsets = compression_onsets(rec);
  double total = 0;
  size_t pairs = 0;
  for (size_t k = 0; k + 1 < nk; ++k) {
    const auto& next = onsets[k + 1];
    size_t j = 0;
    for (size_t t : onsets[k]) {
      while (j < next.size() && next[j] <= t) ++j;
      if (j == next.size()) break;
      total += static_cast<double>(next[j] - t);
      ++pairs;
    }
  }
  if (pairs == 0) return NAN;
  const double mean_delay = total / static_cast<double>(pairs) * dt;
  return 1.0 / mean_delay;
}

}  // namespace crawlerlab
