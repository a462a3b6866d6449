// A trainer's state saved and loaded back through a file, as a run folder's checkpoint is (the
// scalars, then the Q tables streamed after them): for tests of save() and load().
#pragma once

#include <filesystem>
#include <string>
#include <unistd.h>

#include "io/atomic_file.h"
#include "io/binary.h"
#include "learning/trainer.h"

namespace crawlerlab::testing {

// Loads into `to` what `from` saves in `format`.
inline void reload(const Trainer& from, Trainer& to, int format = Trainer::kStateFormat) {
  BinaryWriter w;
  const auto tables = from.save(w, format);
  std::string bytes = w.bytes();
  for (const auto& q : tables) bytes.append(reinterpret_cast<const char*>(q.data()), q.size() * sizeof(double));
  const auto path = std::filesystem::temp_directory_path() / ("crawlerlab_trainer_reload_" + std::to_string(::getpid()));
  write_file_atomic(path, bytes);
  BinaryReader reader(path);
  to.load(reader, format);
  std::filesystem::remove(path);
}

}  // namespace crawlerlab::testing
