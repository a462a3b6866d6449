// Crawler parameters: every constant of docs/model.md, "Constants and their fields" ([crawler]),
// with its value there as default.
#pragma once

#include <limits>
#include <span>
#include <string>

#include "engine/fields.h"

namespace crawlerlab {

// How the suckers move between steps.
enum class Dynamics { overdamped, damped };

// Physical and numerical parameters of one crawler (docs/model.md, "Geometry and units",
// "Overdamped dynamics", "Variants").
struct CrawlerParams {
  int suckers = 12;              // Ns
  int wavelength = 0;            // N, in suckers; 0 means N = Ns
  double omega = 0.1;            // CPG angular frequency
  double amplitude_fraction = 0.25;  // a / x0
  double kappa = 1.0;            // spring constant
  double zeta0 = 1.0;            // friction of a free sucker
  double dt = 0.1;               // time step
  int equilibration_steps = 1000;  // idle steps before any measurement
  double mass = 0.0;             // 0 = overdamped, > 0 = damped
  double adhesion_eps = std::numeric_limits<double>::infinity();  // zeta = zeta0 (1 + eps); eps > 0, inf = infinite
  bool periodic = false;         // ring crawler of paper Appendix A

  bool operator==(const CrawlerParams&) const = default;
};

// Returns N, the CPG periodicity in suckers (Ns when wavelength is 0).
inline int wavelength_of(const CrawlerParams& p) { return p.wavelength > 0 ? p.wavelength : p.suckers; }

// Returns the length scale x0 = 10 / N (the wavelength is always 10 length units).
inline double length_scale(const CrawlerParams& p) { return 10.0 / wavelength_of(p); }

// Returns the CPG amplitude a = amplitude_fraction * x0.
inline double amplitude(const CrawlerParams& p) { return p.amplitude_fraction * length_scale(p); }

// Returns the dynamics implied by the mass (0 = overdamped).
inline Dynamics dynamics_of(const CrawlerParams& p) { return p.mass > 0 ? Dynamics::damped : Dynamics::overdamped; }

// Returns the number of springs: Ns - 1, or Ns for the periodic ring.
inline int spring_count(const CrawlerParams& p) { return p.periodic ? p.suckers : p.suckers - 1; }

// Returns the entries of the engine's per-sucker arrays: whole registers of eight doubles and
// one more, so that the vector step reads a sucker's right neighbour without a bounds check.
inline int padded_lanes(int suckers) { return (suckers + 7) / 8 * 8 + 8; }

// The fields of CrawlerParams, in configuration order ([crawler] in config.toml).
std::span<const Field<CrawlerParams>> crawler_fields();

// An empty error when the parameters are usable, else the first offending field and why.
FieldError validate(const CrawlerParams& p);

}  // namespace crawlerlab
