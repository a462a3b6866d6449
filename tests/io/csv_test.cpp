// CsvWriter: the one row writer of every figure's tables.
#include "io/csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace crawlerlab {
namespace {

TEST(CsvWriter, FormatsEachKindOfFieldOneWay) {
  CsvWriter w({"label", "count", "value"});
  w.row("cc K=2", 3, 0.1);
  w.row(std::string("a,b"), static_cast<size_t>(7), NAN);
  w.row(std::string_view("x\"y"), -2LL, format_num("%.3f", 1.0 / 3));
  EXPECT_EQ(w.text(), "label,count,value\n"
                      "cc K=2,3," + format_exact(0.1) + "\n"
                      "\"a,b\",7,nan\n"
                      "\"x\"\"y\",-2,0.333\n");
}

TEST(CsvWriter, BuildsRowsFieldByField) {
  CsvWriter w(std::vector<std::string>{"p", "d0", "d1", "best"});
  const std::vector<double> drops = {0.5, 0.25};
  w.field("pulse").fields(drops).field(1).end_row();
  EXPECT_EQ(w.text(), "p,d0,d1,best\npulse,0.5,0.25,1\n");
  EXPECT_EQ(split_csv_line("pulse,0.5,0.25,1").size(), 4u);
}

// Found writing the csv_line fuzz target: std::getline dropped a trailing empty field, so a row
// missing its last value ("1,2,") read as a shorter row instead of one with an empty field.
TEST(SplitCsvLine, KeepsEveryFieldEmptyOnesToo) {
  EXPECT_EQ(split_csv_line("a,,b,"), (std::vector<std::string>{"a", "", "b", ""}));
  EXPECT_EQ(split_csv_line(","), (std::vector<std::string>{"", ""}));
  EXPECT_EQ(split_csv_line("x y", ' '), (std::vector<std::string>{"x", "y"}));
  EXPECT_TRUE(split_csv_line("").empty());
}

}  // namespace
}  // namespace crawlerlab
