#include "store/recording.h"

#include <string>

#include "io/atomic_file.h"
#include "io/csv.h"
#include "io/npy.h"

namespace crawlerlab {

void write_recording(const std::filesystem::path& dir, const Recorder& rec) {
  const size_t n = rec.size();
  CsvWriter csv({"step", "t", "cm", "v"});
  for (size_t i = 0; i < n; ++i) csv.row(i + 1, rec.time()[i], rec.center_of_mass()[i], rec.velocity()[i]);
  write_file_atomic(dir / "trajectory.csv", csv.text());
  const size_t ns = static_cast<size_t>(rec.suckers()), nk = static_cast<size_t>(rec.springs());
  write_npy<double>(dir / "positions.npy", rec.positions(), {n, ns});
  write_npy<std::uint8_t>(dir / "adhesion.npy", rec.adhesion(), {n, ns});
  write_npy<std::uint8_t>(dir / "spring_bits.npy", rec.spring_bits(), {n, nk});
  write_npy<std::uint8_t>(dir / "failing.npy", rec.failing(), {n, ns});
}

}  // namespace crawlerlab
