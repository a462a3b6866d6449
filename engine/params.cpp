#include "engine/params.h"

#include <cmath>

namespace crawlerlab {

std::string validate(const CrawlerParams& p) {
  // Upper bound keeps trajectories and kymographs of a sane size; the paper goes to 30.
  if (p.suckers < 2 || p.suckers > 4096) return "suckers must be an integer in 2..4096";
  if (p.wavelength < 0 || p.wavelength > 100000) return "wavelength must be an integer >= 1 (0 = suckers)";
  if (!std::isfinite(p.omega) || p.omega <= 0) return "omega must be a finite number > 0";
  if (!std::isfinite(p.amplitude_fraction) || p.amplitude_fraction < 0 || p.amplitude_fraction >= 1)
    return "amplitude_fraction must be in [0, 1)";
  if (!std::isfinite(p.kappa) || p.kappa <= 0) return "kappa must be a finite number > 0";
  if (!std::isfinite(p.zeta0) || p.zeta0 <= 0) return "zeta0 must be a finite number > 0";
  if (!std::isfinite(p.dt) || p.dt <= 0) return "dt must be a finite number > 0";
  if (p.equilibration_steps < 0) return "equilibration_steps must be >= 0";
  if (!std::isfinite(p.mass) || p.mass < 0) return "mass must be a finite number >= 0";
  if (std::isnan(p.adhesion_eps) || p.adhesion_eps < 0) return "adhesion_eps must be >= 0 (inf = infinite adhesion)";
  if (p.periodic && p.suckers % wavelength_of(p) != 0)
    return "wavelength must divide the number of suckers for a periodic crawler (whole waves on the ring)";
  return {};
}

}  // namespace crawlerlab
