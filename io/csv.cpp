#include "io/csv.h"

#include <cstdio>
#include <sstream>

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
  std::vector<std::string> out;
  std::string cell;
  std::istringstream ss(line);
  while (std::getline(ss, cell, sep)) out.push_back(cell);
  return out;
}

}  // namespace crawlerlab
