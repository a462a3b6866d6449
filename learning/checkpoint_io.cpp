#include "learning/checkpoint_io.h"

#include <cerrno>
#include <cstdio>
#include <unistd.h>

namespace crawlerlab {

namespace fs = std::filesystem;

void write_checkpoint_file(const fs::path& path, const std::string& head,
                           const std::vector<std::span<const double>>& tables) {
  fs::path tmp = path;
  tmp += ".tmp" + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "wb");
  if (!f) throw FileError("cannot write " + path.string() + ": " + std::strerror(errno));
  bool ok = std::fwrite(head.data(), 1, head.size(), f) == head.size();
  for (const auto& t : tables) ok = ok && std::fwrite(t.data(), sizeof(double), t.size(), f) == t.size();
  ok = (std::fclose(f) == 0) && ok;
  std::error_code ec;
  if (ok) fs::rename(tmp, path, ec);
  if (!ok || ec) {
    fs::remove(tmp, ec);
    throw FileError("cannot write " + path.string());
  }
}

CheckpointReader::CheckpointReader(const fs::path& path) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw FileError("cannot read " + path.string() + ": no checkpoint there");
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());
  in_.seekg(0);
}

void CheckpointReader::fail(const std::string& why) const { throw FileError(path_.string() + ": " + why); }

void CheckpointReader::get_raw(void* p, std::size_t n) {
  if (n > remaining()) fail("truncated checkpoint");
  in_.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
  if (!in_) fail("read error");
  pos_ += n;
}

void CheckpointReader::expect_end() {
  if (remaining() != 0) fail("unexpected bytes after the end of the checkpoint");
}

}  // namespace crawlerlab
