// The central pattern generator: rest lengths l_k(t) = x0 + a sin(omega t - k_wave (k+1)).
#pragma once

#include <vector>

#include "engine/aligned.h"
#include "engine/params.h"

namespace crawlerlab {

// Rest length l_k = x0 + a sin(wt - phi_k) = x0 + a (sin wt cos phi_k - cos wt sin phi_k), over a
// lane type V (a double, or a register of springs), from the rotation's sin wt and cos wt.
template <class V>
[[gnu::always_inline]] inline V cpg_rest_length(V x0, V a, V sin_wt, V cos_wt, V cos_phi, V sin_phi) {
  return x0 + a * (sin_wt * cos_phi - cos_wt * sin_phi);
}

// Rest lengths of all springs, advanced by one complex rotation per step instead of one sin per
// spring. The rotation is re-synchronised from the exact time every `kResync` steps, which keeps
// every rest length within 1e-12 of direct evaluation (tested).
class Cpg {
 public:
  static constexpr int kResync = 256;

  // Builds the CPG for `springs` springs of the crawler described by `p`.
  Cpg(const CrawlerParams& p, int springs);

  // Sets the phase to time t and fills the rest lengths.
  void set_time(double t);
  // Advances the phase from t to t_new = t + dt (t_new is the caller's accumulated time).
  // Inline: it runs once per crawler step, inside the training loop.
  void advance(double t_new) {
    if (advance_phase(t_new)) fill();
  }
  // advance() without the rest lengths: returns true when the caller must fill them from
  // terms() (false after a re-synchronisation, which fills them itself). The vector step fills
  // them with whole registers, whose stores its next step's loads then match.
  bool advance_phase(double t_new) {
    if (++since_sync_ >= kResync) {
      set_time(t_new);
      return false;
    }
    const double c = cos_wt_ * cos_step_ - sin_wt_ * sin_step_;
    const double s = sin_wt_ * cos_step_ + cos_wt_ * sin_step_;
    cos_wt_ = c;
    sin_wt_ = s;
    return true;
  }
  // The rest lengths' storage, rest_lengths() writable, for a fill after advance_phase().
  double* rest_lengths_to_fill() { return rest_.data() + 1; }

  // Rest length of every spring at the current time. Padded for the crawler's force loop:
  // index -1 holds the last spring's (the ring's wrap) or 0, index `springs` holds 0.
  const double* rest_lengths() const { return rest_.data() + 1; }
  // The terms of the rest lengths, l_k = x0 + a (sin_wt cos_phi[k] - cos_wt sin_phi[k]), for a
  // vector fill of the same bits.
  // cos_phi and sin_phi are padded with zeros to padded_lanes(springs + 1) entries.
  struct Terms {
    double x0, a, sin_wt, cos_wt;
    const double* cos_phi;
    const double* sin_phi;
  };
  Terms terms() const { return {x0_, a_, sin_wt_, cos_wt_, cos_phi_.data(), sin_phi_.data()}; }
  // Rest length of spring k computed directly with sin (reference for tests).
  double direct_rest_length(int k, double t) const;

 private:
  void fill() {
    // sin(wt - phi) = sin(wt) cos(phi) - cos(wt) sin(phi). Locals, so that the stores to rest_
    // cannot alias the coefficients and the loop vectorises.
    const int n = springs_;
    const double x0 = x0_, a = a_, sw = sin_wt_, cw = cos_wt_;
    const double* cp = cos_phi_.data();
    const double* sp = sin_phi_.data();
    double* r = rest_.data() + 1;
    for (int k = 0; k < n; ++k) r[k] = cpg_rest_length(x0, a, sw, cw, cp[k], sp[k]);
    if (ring_) r[-1] = r[n - 1];
  }
  double x0_, a_, omega_, kw_;
  double cos_wt_ = 1, sin_wt_ = 0, cos_step_, sin_step_;
  int since_sync_ = 0;
  int springs_;
  bool ring_;
  std::vector<double, LineAllocator<double>> cos_phi_, sin_phi_;
  std::vector<double, LineAllocator<double, 56>> rest_;  // springs + 2, see rest_lengths()
};

}  // namespace crawlerlab
