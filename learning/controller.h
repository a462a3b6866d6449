// A controller maps the crawler's observation to an adhesion vector: fixed policies, learned
// policies and learners all are controllers.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "engine/crawler.h"
#include "engine/random.h"

namespace crawlerlab {

class Controller {
 public:
  virtual ~Controller() = default;
  // Fills adhesion (size suckers) for the crawler's current observation; may draw from rng.
  virtual void act(const Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion) = 0;
  // Plays n steps with nothing between the controller and the crawler (no failures, forced
  // suckers or recorder), using `adhesion` (size suckers) as scratch: act(), then step(). A
  // controller may fuse the two as long as it draws the same numbers and gives the same bits.
  virtual void play(Crawler& c, Rng& rng, std::span<std::uint8_t> adhesion, long long n) {
    for (long long s = 0; s < n; ++s) {
      act(c, rng, adhesion);
      c.step(adhesion);
    }
  }
  // A short name for outputs, e.g. "reference-hive".
  virtual std::string name() const = 0;
};

}  // namespace crawlerlab
