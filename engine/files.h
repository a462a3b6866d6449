// File formats that every module writes: atomic writes, NPY matrices, CSV tables.
// Writes go to a temporary file in the same folder and are renamed into place, so a killed run
// leaves complete files or none.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace crawlerlab {

// Thrown for any file that cannot be written or read.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `bytes` to `path` atomically (temporary file + rename).
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);
// Writes the concatenation of `parts` atomically, without joining them in memory first (a
// central Q table is gigabytes).
void write_file_atomic(const std::filesystem::path& path, std::initializer_list<std::string_view> parts);
// Reads a whole file; throws FileError naming the path when it cannot.
std::string read_file(const std::filesystem::path& path);

// A matrix read from an NPY file, converted to double.
struct NpyArray {
  std::vector<std::size_t> shape;
  std::vector<double> data;  // row-major
};

// Serialises a row-major array as NPY version 1.0 ('<f8', '<f4', '|u1', '<i4' or '<i8').
std::string npy_bytes(std::span<const double> data, std::span<const std::size_t> shape);
std::string npy_bytes(std::span<const float> data, std::span<const std::size_t> shape);
std::string npy_bytes(std::span<const std::uint8_t> data, std::span<const std::size_t> shape);
std::string npy_bytes(std::span<const std::int32_t> data, std::span<const std::size_t> shape);
std::string npy_bytes(std::span<const std::int64_t> data, std::span<const std::size_t> shape);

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

// Writes an NPY file atomically, streaming the data (no copy of it in memory).
template <class T>
void write_npy(const std::filesystem::path& path, std::span<const T> data, std::vector<std::size_t> shape) {
  std::size_t n = 1;
  for (auto s : shape) n *= s;
  if (n != data.size()) throw std::invalid_argument("npy: shape does not match the data size");
  const std::string header = npy_header(npy_descr<T>(), shape);
  write_file_atomic(path, {header, std::string_view(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(T))});
}

// Reads an NPY file of any of the dtypes above (little-endian, C order).
NpyArray read_npy(const std::filesystem::path& path);

// Quotes a CSV field when it holds a comma, quote or newline.
std::string csv_field(std::string_view s);

// Formats a double with 17 significant digits (round-trips exactly).
std::string format_exact(double v);

}  // namespace crawlerlab
