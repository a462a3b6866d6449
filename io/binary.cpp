#include "io/binary.h"


namespace crawlerlab {

namespace fs = std::filesystem;

BinaryReader::BinaryReader(const fs::path& path, std::uint64_t trailer) : path_(path), in_(path, std::ios::binary) {
  if (!in_) throw FileError("cannot read " + path.string() + ": no checkpoint there");
  in_.seekg(0, std::ios::end);
  size_ = static_cast<std::uint64_t>(in_.tellg());
  if (size_ < trailer) throw FileError(path.string() + ": truncated checkpoint");
  size_ -= trailer;
  in_.seekg(0);
}

void BinaryReader::fail(const std::string& why) const { throw FileError(path_.string() + ": " + why); }

void BinaryReader::get_raw(void* p, std::size_t n) {
  if (n > remaining()) fail("truncated checkpoint");
  in_.read(static_cast<char*>(p), static_cast<std::streamsize>(n));
  if (!in_) fail("read error");
  pos_ += n;
}

void BinaryReader::expect_end() {
  if (remaining() != 0) fail("unexpected bytes after the end of the checkpoint");
}

}  // namespace crawlerlab
