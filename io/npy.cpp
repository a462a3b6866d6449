#include "io/npy.h"

#include <cstring>

namespace crawlerlab {

namespace fs = std::filesystem;

std::string npy_header(const char* descr, std::span<const std::size_t> shape) {
  std::string dict = std::string("{'descr': '") + descr + "', 'fortran_order': False, 'shape': (";
  for (size_t i = 0; i < shape.size(); ++i) {
    dict += std::to_string(shape[i]);
    if (shape.size() == 1 || i + 1 < shape.size()) dict += ",";
    if (i + 1 < shape.size()) dict += " ";
  }
  dict += "), }";
  // Magic (6) + version (2) + header length (2) + dict + padding + '\n', a multiple of 64.
  const size_t unpadded = 10 + dict.size() + 1;
  dict.append((64 - unpadded % 64) % 64, ' ');
  dict += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(dict.size() & 0xff);
  out += static_cast<char>((dict.size() >> 8) & 0xff);
  return out + dict;
}

NpyArray read_npy(const fs::path& path) { return parse_npy(read_file(path), path.string()); }

NpyArray parse_npy(std::string_view bytes, const std::string& source) {
  auto bad = [&](const std::string& why) { return FileError(source + ": not a readable NPY file (" + why + ")"); };
  if (bytes.size() < 10 || bytes.compare(0, 6, "\x93NUMPY") != 0) throw bad("no NPY magic");
  const int major = static_cast<unsigned char>(bytes[6]);
  size_t hlen, start;
  if (major == 1) {
    hlen = static_cast<unsigned char>(bytes[8]) | (static_cast<size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    start = 10;
  } else {
    if (bytes.size() < 12) throw bad("truncated header");
    hlen = 0;
    for (int i = 0; i < 4; ++i) hlen |= static_cast<size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    start = 12;
  }
  if (hlen > bytes.size() - start) throw bad("truncated header");
  const std::string header(bytes.substr(start, hlen));
  auto value_of = [&](const std::string& key) {
    const auto p = header.find("'" + key + "'");
    if (p == std::string::npos) throw bad("missing " + key);
    const auto colon = header.find(':', p);
    if (colon == std::string::npos) throw bad("malformed " + key);
    return colon + 1;
  };
  const size_t d0 = header.find('\'', value_of("descr"));
  const size_t d1 = d0 == std::string::npos ? d0 : header.find('\'', d0 + 1);
  if (d1 == std::string::npos) throw bad("malformed descr");
  const std::string descr = header.substr(d0 + 1, d1 - d0 - 1);
  const size_t fo = value_of("fortran_order");
  if (header.find("True", fo) < header.find(',', fo)) throw bad("Fortran order");
  const size_t p = header.find('(', value_of("shape"));
  const size_t q = p == std::string::npos ? p : header.find(')', p);
  if (q == std::string::npos) throw bad("malformed shape");
  NpyArray arr;
  // Dimensions: comma-separated decimal integers; anything else is a malformed header.
  size_t n = 1;
  std::size_t i = p + 1;
  while (i < q) {
    while (i < q && (header[i] == ' ' || header[i] == ',')) ++i;
    if (i >= q) break;
    std::size_t dim = 0, digits = 0;
    while (i < q && header[i] >= '0' && header[i] <= '9') {
      if (dim > (SIZE_MAX - 9) / 10) throw bad("shape too large");
      dim = dim * 10 + static_cast<std::size_t>(header[i] - '0');
      ++i, ++digits;
    }
    if (digits == 0) throw bad("malformed shape");
    if (dim != 0 && n > SIZE_MAX / dim) throw bad("shape too large");
    n *= dim;
    arr.shape.push_back(dim);
  }
  const char* body = bytes.data() + start + hlen;
  const size_t avail = bytes.size() - start - hlen;
  auto load = [&](auto tag) {
    using T = decltype(tag);
    if (n > avail / sizeof(T)) throw bad("truncated data");
    arr.data.resize(n);
    for (size_t k = 0; k < n; ++k) {
      T v;
      std::memcpy(&v, body + k * sizeof(T), sizeof(T));
      arr.data[k] = static_cast<double>(v);
    }
  };
  if (descr == "<f8") load(double{});
  else if (descr == "<f4") load(float{});
  else if (descr == "|u1") load(std::uint8_t{});
  else if (descr == "<i4") load(std::int32_t{});
  else if (descr == "<i8") load(std::int64_t{});
  else throw bad("unsupported dtype " + descr);
  return arr;
}

}  // namespace crawlerlab
