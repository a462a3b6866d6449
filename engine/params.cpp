#include "engine/params.h"

#include <array>
#include <cmath>

namespace crawlerlab {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
using F = Field<CrawlerParams>;
// The member of a (const or mutable) CrawlerParams a row describes (FieldAccess).
#define REF(member) [](auto& p) { return &p.member; }
// Upper bounds keep trajectories and kymographs of a sane size and any command's idle steps
// to seconds; the paper goes to 30 suckers.
const std::array<F, 11> kCrawlerFields = {{
    {.name = "suckers", .ref = REF(suckers), .help = "Number of suckers Ns", .min = 2, .max = 4096},
    {.name = "wavelength", .ref = REF(wavelength), .help = "CPG periodicity N in suckers (0 = Ns)", .min = 0,
     .max = 100000, .note = "0 = suckers"},
    {.name = "omega", .ref = REF(omega), .help = "CPG angular frequency", .min = 0, .max = kInf, .min_open = true,
     .max_open = true},
    {.name = "amplitude_fraction", .ref = REF(amplitude_fraction), .help = "CPG amplitude a / x0", .min = 0, .max = 1,
     .max_open = true},
    {.name = "kappa", .ref = REF(kappa), .help = "Spring constant", .min = 0, .max = kInf, .min_open = true,
     .max_open = true},
    {.name = "zeta0", .ref = REF(zeta0), .help = "Friction of a free sucker", .min = 0, .max = kInf, .min_open = true,
     .max_open = true},
    {.name = "dt", .ref = REF(dt), .help = "Time step", .min = 0, .max = kInf, .min_open = true, .max_open = true},
    {.name = "equilibration_steps", .ref = REF(equilibration_steps), .help = "Idle steps before any measurement",
     .min = 0, .max = 10000000, .option = "--equilibration"},
    {.name = "mass", .ref = REF(mass), .help = "Sucker mass m (0 = overdamped)", .min = 0, .max = kInf,
     .max_open = true, .note = "0 = overdamped"},
    {.name = "adhesion_eps", .ref = REF(adhesion_eps),
     .help = "Finite adhesion eps > 0: zeta = zeta0 (1 + eps) (default inf: infinite adhesion)", .min = 0, .max = kInf,
     .min_open = true, .option = "--adhesion", .note = "inf = infinite adhesion, the default"},
    {.name = "periodic", .ref = REF(periodic), .help = "Periodic (ring) crawler of the paper's Appendix A", .min = 0,
     .max = 0, .option = "--periodic"},
}};
#undef REF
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
