// Binary state files (checkpoints): native-endian fields and vectors. A writer collects the
// small fields in memory; the bulk (Q tables) is streamed after them by the caller. A reader
// streams from a file and refuses to read past its end.
#pragma once

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

#include "io/errors.h"

namespace crawlerlab {

class BinaryWriter {
 public:
  // Appends n raw bytes.
  void put_raw(const void* p, std::size_t n) {
    // append, not insert(end, ...): GCC 12 reports a false overlap (-Wrestrict) in insert's
    // path once it is inlined into a caller.
    bytes_.append(static_cast<const char*>(p), n);
  }
  // Appends one trivially copyable value.
  template <class T>
  void put(T v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put_raw(&v, sizeof v);
  }
  // Appends a length and the elements.
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put<std::uint64_t>(v.size());
    put_raw(v.data(), v.size() * sizeof(T));
  }
  const std::string& bytes() const { return bytes_; }

 private:
  std::string bytes_;
};

class BinaryReader {
 public:
  // Opens `path` to read all but its last `trailer` bytes (a checksum the caller checks);
  // throws FileError naming it when it cannot.
  explicit BinaryReader(const std::filesystem::path& path, std::uint64_t trailer = 0);
  // Reads n raw bytes; throws FileError on a truncated file.
  void get_raw(void* p, std::size_t n);
  // Reads one value.
  template <class T>
  T get() {
    T v;
    get_raw(&v, sizeof v);
    return v;
  }
  // Reads a length and the elements.
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > remaining() / sizeof(T)) fail("truncated");
    std::vector<T> v(n);
    get_raw(v.data(), n * sizeof(T));
    return v;
  }
  // Throws FileError unless every byte was read.
  void expect_end();
  // Bytes left to read.
  std::uint64_t remaining() const { return size_ - pos_; }
  // Throws FileError naming the file and `why`.
  [[noreturn]] void fail(const std::string& why) const;

 private:
  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t size_ = 0, pos_ = 0;
};

}  // namespace crawlerlab
