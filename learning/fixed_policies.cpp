#include "learning/fixed_policies.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "engine/theory.h"

namespace crawlerlab {

const std::vector<std::string_view>& fixed_policy_names() {
  static const std::vector<std::string_view> names = {"reference-hive", "reference-hive-hat", "pulse",
                                                      "semi-random",    "random",             "idle"};
  return names;
}

StateActions reference_hive_actions() {
  StateActions a{};
  a[kInnerPullPush] = 1;  // <-|<-
  a[kTailPush] = 1;       // base|<-
  a[kHeadPull] = 1;       // <-|tip
  return a;
}

namespace {
StateActions reference_hive_hat_actions() {
  StateActions a = reference_hive_actions();
  a[kInnerPushPull] = 1;  // ->|->
  a[kTailPush] = 0;       // the tail never adheres
  a[kTailPull] = 0;
  return a;
}
}  // namespace

std::unique_ptr<Controller> make_fixed_policy(std::string_view name, const CrawlerParams& p) {
  if (name == "reference-hive") return std::make_unique<LocalPolicy>("reference-hive", reference_hive_actions(), p.suckers);
  if (name == "reference-hive-hat")
    return std::make_unique<LocalPolicy>("reference-hive-hat", reference_hive_hat_actions(), p.suckers);
  if (name == "idle") return std::make_unique<LocalPolicy>("idle", StateActions{}, p.suckers);
  if (name == "pulse") return std::make_unique<PulsePolicy>(p);
  if (name == "semi-random") return std::make_unique<RandomPolicy>(false, p.suckers);
  if (name == "random") return std::make_unique<RandomPolicy>(true, p.suckers);
  return nullptr;
}

PulsePolicy::PulsePolicy(const CrawlerParams& p)
    : ends_("pulse", reference_hive_actions(), p.suckers), omega_(p.omega), alpha_(continuum_phase_lag(p)),
      k_(2 * std::numbers::pi / wavelength_of(p)), wavelength_(wavelength_of(p)),
      waves_((p.suckers + wavelength_of(p) - 1) / wavelength_of(p)) {}

void PulsePolicy::act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) {
  const int ns = c.suckers();
  // The ring has no tail or head: every sucker follows the pulse (paper Appendix A).
  const bool ring = c.params().periodic;
  if (ring) std::fill(adhesion.begin(), adhesion.begin() + ns, 0);
  else ends_.act(c, rng, adhesion);
  for (int i = 1; i < ns - 1; ++i) adhesion[i] = 0;
  // docs/model.md, "Fixed policies": index floor(((omega t - alpha + 3 pi / 2) / k + N j) mod Ns). When N does not
  // divide Ns the anchors live on the whole waves covering the crawler (period N * waves) and
  // only those landing on the crawler count; for N | Ns this is exactly the formula above.
  const double period = static_cast<double>(wavelength_) * waves_;
  const double base = (omega_ * c.time() - alpha_ + 1.5 * std::numbers::pi) / k_;
  for (int j = 0; j < waves_; ++j) {
    double pos = std::fmod(base + static_cast<double>(wavelength_) * j, period);
    if (pos < 0) pos += period;
    const int idx = static_cast<int>(std::floor(pos));
    if (ring ? idx < ns : (idx > 0 && idx < ns - 1)) adhesion[idx] = 1;
  }
}

RandomPolicy::RandomPolicy(bool all_random, int suckers)
    : all_random_(all_random), ends_("ends", reference_hive_actions(), suckers) {}

void RandomPolicy::act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) {
  const int ns = c.suckers();
  if (all_random_) {
    for (int i = 0; i < ns; ++i) adhesion[i] = rng.bit();
    return;
  }
  ends_.act(c, rng, adhesion);
  for (int i = 1; i < ns - 1; ++i) adhesion[i] = rng.bit();
}

}  // namespace crawlerlab
