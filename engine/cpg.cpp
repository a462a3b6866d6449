#include "engine/cpg.h"

#include <cmath>
#include <numbers>

namespace crawlerlab {

Cpg::Cpg(const CrawlerParams& p, int springs)
    : x0_(length_scale(p)), a_(amplitude(p)), omega_(p.omega),
      kw_(2 * std::numbers::pi / wavelength_of(p)),
      cos_step_(std::cos(p.omega * p.dt)), sin_step_(std::sin(p.omega * p.dt)),
      springs_(springs), ring_(p.periodic), cos_phi_(static_cast<size_t>(padded_lanes(springs + 1)), 0.0),
      sin_phi_(static_cast<size_t>(padded_lanes(springs + 1)), 0.0), rest_(static_cast<size_t>(padded_lanes(springs + 1) + 2), 0.0) {
  for (int k = 0; k < springs; ++k) {
    cos_phi_[k] = std::cos(kw_ * (k + 1));  // the k+1 of docs/model.md, "Overdamped dynamics"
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

double Cpg::direct_rest_length(int k, double t) const {
  return x0_ + a_ * std::sin(omega_ * t - kw_ * (k + 1));
}

}  // namespace crawlerlab
