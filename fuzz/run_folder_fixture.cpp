#include "run_folder_fixture.h"

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace crawlerlab::fuzz {

namespace fs = std::filesystem;

namespace {

fs::path make_folder() {
  std::string dir = (fs::temp_directory_path() / "crawlerlab-fuzz-XXXXXX").string();
  if (!mkdtemp(dir.data())) std::abort();
  static const fs::path made = dir;
  std::atexit([] {
    std::error_code ec;
    fs::remove_all(made, ec);
  });
  return dir;
}

}  // namespace

const RunFolder& fuzz_run_folder(bool keyed) {
  static const fs::path root = make_folder();
  static const RunFolder hive = [] {
    TrainParams p;
    p.arch = ArchKind::hive;
    p.crawler.suckers = 4;
    return RunFolder::create(root / "run", resolve(p));
  }();
  if (!keyed) return hive;
  static const RunFolder cc = [] {
    TrainParams p;
    p.arch = ArchKind::cc;
    p.centers = 2;
    p.crawler.suckers = 4;
    return RunFolder::create(root / "run-cc", resolve(p));
  }();
  return cc;
}

void write_run_file(const char* name, std::string_view bytes, bool keyed) {
  // A plain write: the readers see exactly these bytes, and the fuzzer's speed matters more
  // than atomicity here.
  std::ofstream f(fuzz_run_folder(keyed).dir() / name, std::ios::binary | std::ios::trunc);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) std::abort();
}

}  // namespace crawlerlab::fuzz
