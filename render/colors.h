// Colours shared by every scene, so a crawler, its live strip and a kymograph figure read alike.
#pragma once

#include <cstdint>

namespace crawlerlab::render {

// An 8-bit RGBA colour.
struct Color {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  // Returns the colour as 0xRRGGBBAA.
  std::uint32_t packed() const { return (std::uint32_t{r} << 24) | (std::uint32_t{g} << 16) | (std::uint32_t{b} << 8) | a; }
  // Returns the colour with alpha `alpha`.
  Color with_alpha(std::uint8_t alpha) const { return {r, g, b, alpha}; }
};

// Returns a colour from 0xRRGGBB.
constexpr Color rgb(std::uint32_t hex) {
  return {static_cast<std::uint8_t>(hex >> 16), static_cast<std::uint8_t>(hex >> 8), static_cast<std::uint8_t>(hex), 255};
}

// Returns a + (b - a) * t per channel, t clamped to [0, 1].
Color mix(Color a, Color b, double t);

// The palette (colour-blind safe pairs: blue/vermillion for springs, orange/grey for suckers).
struct Palette {
  Color background = rgb(0xffffff);
  Color panel = rgb(0xf7f8fa);
  Color text = rgb(0x1f2933);
  Color muted_text = rgb(0x616e7c);
  Color grid = rgb(0xd9dee4);
  Color compressed = rgb(0x2166ac);   // spring bit 0
  Color elongated = rgb(0xd6604d);    // spring bit 1
  Color neutral_spring = rgb(0xb8bec6);
  Color adhering = rgb(0xe08214);     // sucker anchored
  Color idle = rgb(0xe4e7eb);         // sucker free
  Color idle_edge = rgb(0x7b8794);
  Color failing = rgb(0xc51b7d);          // a failing sucker's frame and cross; its anchored steps in strips
  Color failing_idle = rgb(0xf1b6da);     // a failing sucker's idle steps in strips and kymographs
  Color center_of_mass = rgb(0x1f2933);
  Color head_line = rgb(0x1b7837);        // a strip's line at the head's first position
  Color ground = rgb(0xe9e4da);
  Color ground_stripe = rgb(0xd8d0c2);
};

// Returns the colour of a spring with tension t (scaled so that |t| = 1 is fully saturated).
Color spring_color(const Palette& p, double scaled_tension);

}  // namespace crawlerlab::render
