#include "io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace crawlerlab {

namespace fs = std::filesystem;

namespace {
// Threads of one process get distinct temporaries too (reproduce trains runs in parallel).
std::atomic<unsigned long> g_temp_counter{0};
}  // namespace

AtomicFile::AtomicFile(fs::path target, bool open_stream) : target_(std::move(target)) {
  const fs::path dir = target_.has_parent_path() ? target_.parent_path() : fs::path(".");
  // Built piecewise: GCC 12 warns falsely (-Wrestrict) on a chain of string operator+.
  std::string name = ".";
  name += target_.filename().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  name += "-";
  name += std::to_string(g_temp_counter++);
  temp_ = dir / name;
  if (open_stream) {
    f_ = std::fopen(temp_.c_str(), "wb");
    if (!f_) throw FileError("cannot write " + target_.string() + ": " + std::strerror(errno));
  }
}

AtomicFile::~AtomicFile() {
  if (committed_) return;
  if (f_) std::fclose(f_);
  std::error_code ec;
  fs::remove(temp_, ec);
}

void AtomicFile::fail(const std::string& why) {
  if (f_) std::fclose(f_);
  f_ = nullptr;
  std::error_code ec;
  fs::remove(temp_, ec);
  throw FileError("cannot write " + target_.string() + ": " + why);
}

void AtomicFile::write(const void* data, std::size_t n) {
  if (!f_) throw FileError("cannot write " + target_.string() + ": not open");
  // fwrite with a null pointer is undefined even for zero bytes (an empty NPY body).
  if (n == 0) return;
  if (std::fwrite(data, 1, n, f_) != n) fail(std::strerror(errno));
}

void AtomicFile::commit() {
  if (f_) {
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    if (!closed) fail(std::strerror(errno));
  }
  std::error_code ec;
  fs::rename(temp_, target_, ec);
  if (ec) fail(ec.message());
  committed_ = true;
}

void write_file_atomic(const fs::path& path, std::string_view bytes) { write_file_atomic(path, {bytes}); }

void write_file_atomic(const fs::path& path, std::initializer_list<std::string_view> parts) {
  AtomicFile f(path);
  for (std::string_view bytes : parts) f.write(bytes);
  f.commit();
}

std::string read_file(const fs::path& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw FileError("cannot read " + path.string() + ": it is a folder");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot read " + path.string() + (fs::exists(path, ec) ? "" : ": no such file"));
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace crawlerlab
