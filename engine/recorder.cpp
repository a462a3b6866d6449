#include "engine/recorder.h"

#include <string>

#include "engine/files.h"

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

void Recorder::clear() {
  time_.clear();
  cm_.clear();
  v_.clear();
  x_.clear();
  adhesion_.clear();
  bits_.clear();
  failing_.clear();
}

void Recorder::write(const std::filesystem::path& dir) const {
  const size_t n = size();
  std::string csv = "step,t,cm,v\n";
  for (size_t i = 0; i < n; ++i)
    csv += std::to_string(i + 1) + "," + format_exact(time_[i]) + "," + format_exact(cm_[i]) + "," +
           format_exact(v_[i]) + "\n";
  write_file_atomic(dir / "trajectory.csv", csv);
  const size_t ns = static_cast<size_t>(suckers_), nk = static_cast<size_t>(springs_);
  write_npy<double>(dir / "positions.npy", x_, {n, ns});
  write_npy<std::uint8_t>(dir / "adhesion.npy", adhesion_, {n, ns});
  write_npy<std::uint8_t>(dir / "spring_bits.npy", bits_, {n, nk});
  write_npy<std::uint8_t>(dir / "failing.npy", failing_, {n, ns});
}

}  // namespace crawlerlab
