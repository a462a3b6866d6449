// Fuzzes the checkpoint readers (`train --resume`, `reproduce`, `sweep`). The first byte picks
// the layer: even, the bytes after it are a trainer state for Trainer::load (past the
// checksum, so every field check is reached); odd, they are a whole checkpoint.bin for
// RunFolder::resume (magic, digest, CRC-32); and the run: bit 1 clear, hive on 4 suckers
// (dense tables), set, cc K=2 on 4 suckers (keyed tables: key, visited rows). Bad input must
// be a FileError; anything else (another exception, a crash, a sanitizer report) is a finding.
#include <cstdint>
#include <string_view>

#include "io/binary.h"
#include "learning/trainer.h"
#include "run_folder_fixture.h"

using namespace crawlerlab;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view rest(reinterpret_cast<const char*>(data) + 1, size - 1);
  const bool keyed = (data[0] & 2) != 0;
  const RunFolder& folder = fuzz::fuzz_run_folder(keyed);
  try {
    if (data[0] % 2 == 0) {
      fuzz::write_run_file("state.bin", rest, keyed);
      Trainer t(folder.params());
      BinaryReader r(folder.dir() / "state.bin");
      t.load(r);
    } else {
      fuzz::write_run_file("checkpoint.bin", rest, keyed);
      (void)folder.resume();
    }
  } catch (const FileError&) {
  }
  return 0;
}
