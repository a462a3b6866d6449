#include "render/colors.h"

#include <algorithm>
#include <cmath>

namespace crawlerlab::render {

Color mix(Color a, Color b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  auto ch = [t](std::uint8_t x, std::uint8_t y) {
    return static_cast<std::uint8_t>(std::lround(x + (static_cast<double>(y) - x) * t));
  };
  return {ch(a.r, b.r), ch(a.g, b.g), ch(a.b, b.b), ch(a.a, b.a)};
}

Color spring_color(const Palette& p, double scaled_tension) {
  // A short neutral zone only: the sign is what the suckers sense, so it must show.
  const double s = std::clamp(scaled_tension, -1.0, 1.0);
  const double t = 0.35 + 0.65 * std::abs(s);
  return mix(p.neutral_spring, s < 0 ? p.compressed : p.elongated, t);
}

}  // namespace crawlerlab::render
