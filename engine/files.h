// File formats that every module writes: atomic writes, NPY matrices, CSV tables.
// Writes go to a temporary file in the same folder and are renamed into place, so a killed run
// leaves complete files or none.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace crawlerlab {

// Thrown for any file that cannot be written or read.
class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Writes `bytes` to `path` atomically (temporary file + rename).
void write_file_atomic(const std::filesystem::path& path, std::string_view bytes);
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

// Writes an NPY file atomically.
template <class T>
void write_npy(const std::filesystem::path& path, std::span<const T> data, std::vector<std::size_t> shape) {
  write_file_atomic(path, npy_bytes(data, shape));
}

// Reads an NPY file of any of the dtypes above (little-endian, C order).
NpyArray read_npy(const std::filesystem::path& path);

// Quotes a CSV field when it holds a comma, quote or newline.
std::string csv_field(std::string_view s);

// Formats a double with 17 significant digits (round-trips exactly).
std::string format_exact(double v);

}  // namespace crawlerlab
