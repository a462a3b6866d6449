// Per-step recording of a trajectory: time, CM, velocity, positions, adhesion, spring bits and
// failing suckers. Scenes draw from it; store/recording.h writes it as NPY/CSV.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "engine/crawler.h"

namespace crawlerlab {

class Recorder {
 public:
  // Prepares to record a crawler of `suckers` suckers and `springs` springs.
  Recorder(int suckers, int springs);

  // Appends the state left by the crawler's last step (and which suckers failed, if known).
  void record(const Crawler& c, std::span<const std::uint8_t> failing = {});
  // Forgets every recorded step.
  void clear();
  // Allocates room for `steps` more steps at once (no doubling: a long recording is sized once).
  void reserve(std::size_t steps);
  // Bytes one recorded step of this crawler holds in memory.
  static std::size_t bytes_per_step(int suckers, int springs) {
    return 4 * sizeof(double) + sizeof(double) * static_cast<std::size_t>(suckers) + 2 * static_cast<std::size_t>(suckers) +
           static_cast<std::size_t>(springs);
  }

  std::size_t size() const { return time_.size(); }
  int suckers() const { return suckers_; }
  int springs() const { return springs_; }
  const std::vector<double>& time() const { return time_; }
  const std::vector<double>& center_of_mass() const { return cm_; }
  const std::vector<double>& velocity() const { return v_; }
  // Row-major (steps x suckers).
  const std::vector<double>& positions() const { return x_; }
  // Row-major (steps x suckers).
  const std::vector<std::uint8_t>& adhesion() const { return adhesion_; }
  // Row-major (steps x springs).
  const std::vector<std::uint8_t>& spring_bits() const { return bits_; }
  // Row-major (steps x suckers).
  const std::vector<std::uint8_t>& failing() const { return failing_; }

 private:
  int suckers_, springs_;
  std::vector<double> time_, cm_, v_, x_;
  std::vector<std::uint8_t> adhesion_, bits_, failing_;
};

}  // namespace crawlerlab
