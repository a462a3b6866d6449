#include "io/csv.h"

#include <cstdio>

namespace crawlerlab {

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

std::string format_num(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

CsvWriter::CsvWriter(std::initializer_list<std::string_view> header) {
  for (std::string_view h : header) field(h);
  end_row();
}

CsvWriter::CsvWriter(const std::vector<std::string>& header) {
  for (const auto& h : header) field(h);
  end_row();
}

CsvWriter& CsvWriter::raw(std::string_view s) {
  if (row_open_) text_ += ',';
  text_ += s;
  row_open_ = true;
  return *this;
}

CsvWriter& CsvWriter::field(std::string_view text) { return raw(csv_field(text)); }

CsvWriter& CsvWriter::field(double v) { return raw(format_exact(v)); }

CsvWriter& CsvWriter::fields(std::span<const double> values) {
  for (double v : values) field(v);
  return *this;
}

CsvWriter& CsvWriter::end_row() {
  text_ += '\n';
  row_open_ = false;
  return *this;
}

std::vector<std::string> split_csv_line(const std::string& line, char sep) {
  // Every separator ends a field, a trailing one too ("a,b," is three fields, the last empty),
  // so a row with a missing last value is seen as such.
  std::vector<std::string> out;
  if (line.empty()) return out;
  for (std::size_t start = 0;;) {
    const std::size_t end = line.find(sep, start);
    out.push_back(line.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (end == std::string::npos) return out;
    start = end + 1;
  }
}

}  // namespace crawlerlab
