#include "core/common/parse_number.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(ParseUnsigned, ReadsWholeNumbersUpToTheLimit) {
  EXPECT_EQ(*parse_unsigned("0", "--seed"), 0u);
  EXPECT_EQ(*parse_unsigned("42", "--seed"), 42u);
  EXPECT_EQ(*parse_unsigned("18446744073709551615", "--seed"), UINT64_MAX);
  EXPECT_EQ(*parse_unsigned("65535", "port", 65535), 65535u);
}

TEST(ParseUnsigned, RefusesNegativeOverflowAndNonNumbersNamingTheValue) {
  // strtoull("-3") would be 18446744073709551613; these must all be errors.
  for (const char* bad : {"-3", "18446744073709551616", "99999999999999999999999", "", " 7", "7 ",
                          "+7", "12abc", "0x10", "1e3", "3.0"}) {
    Result<uint64_t> r = parse_unsigned(bad, "--seed");
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_NE(r.error().find("--seed is '" + std::string(bad) + "'"), std::string::npos)
        << r.error();
  }
  Result<uint64_t> r = parse_unsigned("65536", "port", 65535);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("0-65535"), std::string::npos) << r.error();
}

}  // namespace
}  // namespace psoloc
