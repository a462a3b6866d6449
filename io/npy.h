// NPY (numpy's format, version 1.0) matrices: written streaming through the atomic writer, read
// back as doubles.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "io/atomic_file.h"

namespace crawlerlab {

// A matrix read from an NPY file, converted to double.
struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<double> data;  // row-major
};

// The NPY header (magic, version, dictionary, padding) for `descr` ("<f8", "|u1", ...) and `shape`.
std::string npy_header(const char* descr, std::span<const std::size_t> shape);
// The NPY dtype string of T.
template <class T>
constexpr const char* npy_descr() {
  if constexpr (std::is_same_v<T, double>) return "<f8";
  else if constexpr (std::is_same_v<T, float>) return "<f4";
  else if constexpr (std::is_same_v<T, std::uint8_t>) return "|u1";
  else if constexpr (std::is_same_v<T, std::int32_t>) return "<i4";
  else return "<i8";
}

// Writes an NPY file atomically from consecutive pieces of its data (row-major), streamed:
// neither the data nor the pieces are copied in memory.
template <class T>
void write_npy_pieces(const std::filesystem::path& path, std::span<const std::span<const T>> pieces,
                      std::vector<std::size_t> shape) {
  std::size_t n = 1, have = 0;
  for (auto s : shape) n *= s;
  for (const auto& piece : pieces) have += piece.size();
  if (n != have) throw std::invalid_argument("npy: shape does not match the data size");
  AtomicFile f(path);
  f.write(npy_header(npy_descr<T>(), shape));
  for (const auto& piece : pieces) f.write(piece.data(), piece.size() * sizeof(T));
  f.commit();
}

// Writes an NPY file atomically, streaming the data (no copy of it in memory).
template <class T>
void write_npy(const std::filesystem::path& path, std::span<const T> data, std::vector<std::size_t> shape) {
  const std::span<const T> one[] = {data};
  write_npy_pieces<T>(path, one, std::move(shape));
}

// Reads an NPY file of any of the dtypes above (little-endian, C order); throws FileError
// naming the file and what is wrong with it.
NpyArray read_npy(const std::filesystem::path& path);
// Reads the bytes of an NPY file read from `source` (named in messages); throws FileError as above.
NpyArray parse_npy(std::string_view bytes, const std::string& source);

}  // namespace crawlerlab
