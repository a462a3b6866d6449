#include "engine/files.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace crawlerlab {

namespace fs = std::filesystem;

void write_file_atomic(const fs::path& path, std::string_view bytes) { write_file_atomic(path, {bytes}); }

void write_file_atomic(const fs::path& path, std::initializer_list<std::string_view> parts) {
  const fs::path dir = path.has_parent_path() ? path.parent_path() : fs::path(".");
  // Built piecewise: GCC 12 warns falsely (-Wrestrict) on a chain of string operator+.
  std::string name = ".";
  name += path.filename().string();
  name += ".tmp";
  name += std::to_string(::getpid());
  const fs::path tmp = dir / name;
  {
    std::FILE* f = std::fopen(tmp.c_str(), "wb");
    if (!f) throw FileError("cannot write " + path.string() + ": " + std::strerror(errno));
    bool ok = true;
    for (std::string_view bytes : parts) ok = ok && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) {
      std::remove(tmp.c_str());
      throw FileError("cannot write " + path.string() + ": " + std::strerror(errno));
    }
  }
  std::error_code ec;
  fs::rename(tmp, path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw FileError("cannot write " + path.string() + ": " + ec.message());
  }
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw FileError("cannot read " + path.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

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

namespace {

template <class T>
std::string npy_impl(const char* descr, std::span<const T> data, std::span<const std::size_t> shape) {
  std::size_t n = 1;
  for (auto s : shape) n *= s;
  if (n != data.size()) throw std::invalid_argument("npy: shape does not match the data size");
  std::string out = npy_header(descr, shape);
  out.append(reinterpret_cast<const char*>(data.data()), data.size() * sizeof(T));
  return out;
}

}  // namespace

std::string npy_bytes(std::span<const double> d, std::span<const std::size_t> s) { return npy_impl("<f8", d, s); }
std::string npy_bytes(std::span<const float> d, std::span<const std::size_t> s) { return npy_impl("<f4", d, s); }
std::string npy_bytes(std::span<const std::uint8_t> d, std::span<const std::size_t> s) { return npy_impl("|u1", d, s); }
std::string npy_bytes(std::span<const std::int32_t> d, std::span<const std::size_t> s) { return npy_impl("<i4", d, s); }
std::string npy_bytes(std::span<const std::int64_t> d, std::span<const std::size_t> s) { return npy_impl("<i8", d, s); }

NpyArray read_npy(const fs::path& path) {
  const std::string bytes = read_file(path);
  auto bad = [&](const std::string& why) { return FileError(path.string() + ": not a readable NPY file (" + why + ")"); };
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
  if (start + hlen > bytes.size()) throw bad("truncated header");
  const std::string header = bytes.substr(start, hlen);
  auto field = [&](const std::string& key) {
    auto p = header.find("'" + key + "'");
    if (p == std::string::npos) throw bad("missing " + key);
    return p + key.size() + 2;
  };
  size_t p = header.find('\'', header.find(':', field("descr")));
  const std::string descr = header.substr(p + 1, header.find('\'', p + 1) - p - 1);
  if (header.find("True", field("fortran_order")) < header.find(',', field("fortran_order"))) throw bad("Fortran order");
  p = header.find('(', field("shape"));
  const size_t q = header.find(')', p);
  NpyArray arr;
  std::string dims = header.substr(p + 1, q - p - 1);
  std::stringstream ss(dims);
  std::string tok;
  while (std::getline(ss, tok, ',')) {
    if (tok.find_first_not_of(" ") == std::string::npos) continue;
    arr.shape.push_back(std::stoull(tok));
  }
  size_t n = 1;
  for (auto s : arr.shape) n *= s;
  const char* body = bytes.data() + start + hlen;
  const size_t avail = bytes.size() - start - hlen;
  arr.data.resize(n);
  auto load = [&](auto tag) {
    using T = decltype(tag);
    if (avail < n * sizeof(T)) throw bad("truncated data");
    for (size_t i = 0; i < n; ++i) {
      T v;
      std::memcpy(&v, body + i * sizeof(T), sizeof(T));
      arr.data[i] = static_cast<double>(v);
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

std::string csv_field(std::string_view s) {
  if (s.find_first_of(",\"\n") == std::string_view::npos) return std::string(s);
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string format_exact(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

}  // namespace crawlerlab
