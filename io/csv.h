// CSV tables and the number formats every output uses: one row writer, one exact formatter
// (17 significant digits, which round-trips), one printf-style formatter for reports.
#pragma once

#include <concepts>
#include <initializer_list>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace crawlerlab {

// Quotes a CSV field when it holds a comma, quote or newline.
std::string csv_field(std::string_view s);

// Formats a double with 17 significant digits (round-trips exactly).
std::string format_exact(double v);

// printf-formats one number ("%.4f", "%g", ...), for report tables and labels.
std::string format_num(const char* format, double v);

// One CSV table, built row by row: the one place where output rows are assembled. Text fields
// are quoted when needed (csv_field), integers written in decimal, doubles with format_exact, so
// every table of every figure formats a number alike. Already formatted numbers (format_num)
// are passed as text.
class CsvWriter {
 public:
  // Starts the table with its header row.
  explicit CsvWriter(std::initializer_list<std::string_view> header);
  explicit CsvWriter(const std::vector<std::string>& header);

  // Appends one field to the current row.
  CsvWriter& field(std::string_view text);
  CsvWriter& field(const char* text) { return field(std::string_view(text)); }
  CsvWriter& field(const std::string& text) { return field(std::string_view(text)); }
  CsvWriter& field(double v);
  CsvWriter& field(std::integral auto v) { return raw(std::to_string(v)); }
  // Appends each value as a field (format_exact).
  CsvWriter& fields(std::span<const double> values);
  // Ends the current row.
  CsvWriter& end_row();
  // Appends a whole row of fields and ends it.
  template <class... F>
  CsvWriter& row(const F&... f) {
    (field(f), ...);
    return end_row();
  }

  // The table so far (header and every ended row), ready for write_file_atomic.
  const std::string& text() const { return text_; }

 private:
  CsvWriter& raw(std::string_view s);
  std::string text_;
  bool row_open_ = false;
};

// Splits one CSV line at `sep` (no quoting: the files CrawlerLab reads back hold none).
std::vector<std::string> split_csv_line(const std::string& line, char sep = ',');

}  // namespace crawlerlab
