#include "engine/cpg.h"

#include <cmath>
#include <numbers>

namespace crawlerlab {

Cpg::Cpg(const CrawlerParams& p, int springs)
    : x0_(length_scale(p)), a_(amplitude(p)), omega_(p.omega),
      kw_(2 * std::numbers::pi / wavelength_of(p)),
      cos_step_(std::cos(p.omega * p.dt)), sin_step_(std::sin(p.omega * p.dt)),
      cos_phi_(springs), sin_phi_(springs), rest_(springs) {
  for (int k = 0; k < springs; ++k) {
    cos_phi_[k] = std::cos(kw_ * (k + 1));  // the k+1 of MODEL.md section 2
    sin_phi_[k] = std::sin(kw_ * (k + 1));
  }
  set_time(0.0);
}

void Cpg::set_time(double t) {
  cos_wt_ = std::cos(omega_ * t);
  sin_wt_ = std::sin(omega_ * t);
  since_sync_ = 0;
  fill();
}

void Cpg::advance(double t_new) {
  if (++since_sync_ >= kResync) {
    set_time(t_new);
    return;
  }
  const double c = cos_wt_ * cos_step_ - sin_wt_ * sin_step_;
  const double s = sin_wt_ * cos_step_ + cos_wt_ * sin_step_;
  cos_wt_ = c;
  sin_wt_ = s;
  fill();
}

void Cpg::fill() {
  // sin(wt - phi) = sin(wt) cos(phi) - cos(wt) sin(phi)
  const int n = static_cast<int>(rest_.size());
  for (int k = 0; k < n; ++k) rest_[k] = x0_ + a_ * (sin_wt_ * cos_phi_[k] - cos_wt_ * sin_phi_[k]);
}

double Cpg::direct_rest_length(int k, double t) const {
  return x0_ + a_ * std::sin(omega_ * t - kw_ * (k + 1));
}

}  // namespace crawlerlab
