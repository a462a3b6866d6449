// CSV tables and the number formats every output uses: one row writer, one exact formatter
// (17 significant digits, which round-trips), one printf-style formatter for reports.
#pragma once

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

// Splits one CSV line at `sep` (no quoting: the files CrawlerLab reads back hold none).
std::vector<std::string> split_csv_line(const std::string& line, char sep = ',');

}  // namespace crawlerlab
