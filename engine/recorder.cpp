#include "engine/recorder.h"


namespace crawlerlab {

Recorder::Recorder(int suckers, int springs) : suckers_(suckers), springs_(springs) {}

void Recorder::record(const Crawler& c, std::span<const std::uint8_t> failing) {
  time_.push_back(c.time());
  cm_.push_back(c.center_of_mass());
  v_.push_back(c.velocity());
  x_.insert(x_.end(), c.positions().begin(), c.positions().end());
  adhesion_.insert(adhesion_.end(), c.adhesion().begin(), c.adhesion().end());
  bits_.insert(bits_.end(), c.spring_bits().begin(), c.spring_bits().end());
  if (failing.empty()) failing_.insert(failing_.end(), static_cast<size_t>(suckers_), 0);
  else failing_.insert(failing_.end(), failing.begin(), failing.end());
}

void Recorder::reserve(std::size_t steps) {
  const std::size_t n = size() + steps, ns = static_cast<std::size_t>(suckers_);
  time_.reserve(n);
  cm_.reserve(n);
  v_.reserve(n);
  x_.reserve(n * ns);
  adhesion_.reserve(n * ns);
  bits_.reserve(n * static_cast<std::size_t>(springs_));
  failing_.reserve(n * ns);
}

void Recorder::clear() {
  time_.clear();
  cm_.clear();
  v_.clear();
  x_.clear();
  adhesion_.clear();
  bits_.clear();
  failing_.clear();
}

}  // namespace crawlerlab
