#include "core/io/csv_line.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

using Fields = std::vector<std::string>;

TEST(CsvLine, SplitsOnCommasAndKeepsEmptyFields) {
  EXPECT_EQ(split_csv_line("scan,x,y"), (Fields{"scan", "x", "y"}));
  EXPECT_EQ(split_csv_line("1,,3"), (Fields{"1", "", "3"}));
  // A trailing comma is an empty last field (an empty sigma or rejection column).
  EXPECT_EQ(split_csv_line("1,2,"), (Fields{"1", "2", ""}));
  EXPECT_EQ(split_csv_line(""), Fields{});
}

TEST(CsvLine, FindsAColumnByItsHeaderName) {
  const Fields header = split_csv_line("scan,status,x");
  EXPECT_EQ(csv_column(header, "scan"), 0);
  EXPECT_EQ(csv_column(header, "x"), 2);
  EXPECT_EQ(csv_column(header, "theta"), -1);
}

}  // namespace
}  // namespace psoloc
