#include "engine/params.h"

#include <array>
#include <cmath>

namespace crawlerlab {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using F = Field<CrawlerParams>;
// Upper bounds keep trajectories and kymographs of a sane size and any command's idle steps
// to seconds; the paper goes to 30 suckers.
const std::array<F, 11> kCrawlerFields = {{
    {"suckers", [](CrawlerParams& p) -> FieldRef { return &p.suckers; }, "Number of suckers Ns", 2, 4096,
     "must be an integer in 2..4096"},
    {"wavelength", [](CrawlerParams& p) -> FieldRef { return &p.wavelength; },
     "CPG periodicity N in suckers (0 = Ns)", 0, 100000, "must be in 0..100000 (0 = suckers)"},
    {"omega", [](CrawlerParams& p) -> FieldRef { return &p.omega; }, "CPG angular frequency", 0, kInf,
     "must be a finite number > 0", "", true, true},
    {"amplitude_fraction", [](CrawlerParams& p) -> FieldRef { return &p.amplitude_fraction; },
     "CPG amplitude a / x0", 0, 1, "must be in [0, 1)", "", false, true},
    {"kappa", [](CrawlerParams& p) -> FieldRef { return &p.kappa; }, "Spring constant", 0, kInf,
     "must be a finite number > 0", "", true, true},
    {"zeta0", [](CrawlerParams& p) -> FieldRef { return &p.zeta0; }, "Friction of a free sucker", 0, kInf,
     "must be a finite number > 0", "", true, true},
    {"dt", [](CrawlerParams& p) -> FieldRef { return &p.dt; }, "Time step", 0, kInf, "must be a finite number > 0", "",
     true, true},
    {"equilibration_steps", [](CrawlerParams& p) -> FieldRef { return &p.equilibration_steps; },
     "Idle steps before any measurement", 0, 10000000, "must be in 0..10000000", "--equilibration"},
    {"mass", [](CrawlerParams& p) -> FieldRef { return &p.mass; }, "Sucker mass m (0 = overdamped)", 0, kInf,
     "must be a finite number >= 0", "", false, true},
    {"adhesion_eps", [](CrawlerParams& p) -> FieldRef { return &p.adhesion_eps; },
     "Finite adhesion eps > 0: zeta = zeta0 (1 + eps) (default inf: infinite adhesion)", 0, kInf,
     "must be a number > 0 (inf = infinite adhesion, the default)", "--adhesion", true, false},
    {"periodic", [](CrawlerParams& p) -> FieldRef { return &p.periodic; },
     "Periodic (ring) crawler of the paper's Appendix A", 0, 0, "", "--periodic"},
}};
}  // namespace

std::span<const Field<CrawlerParams>> crawler_fields() { return kCrawlerFields; }

FieldError validate(const CrawlerParams& p) {
  if (auto err = check_fields(p, crawler_fields()); !err.empty()) return err;
  if (p.periodic && p.suckers % wavelength_of(p) != 0)
    return {"wavelength",
            "wavelength must divide the number of suckers for a periodic crawler (whole waves on the ring)"};
  return {};
}

}  // namespace crawlerlab
