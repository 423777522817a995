// VmRSS from /proc/<pid>/status.
#include "tools/lab/load/process_rss.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(ProcessRss, ParsesTheVmRssLine) {
  const char* status =
      "Name:\tpsoloc\nVmPeak:\t  200000 kB\nVmRSS:\t   12345 kB\nRssAnon:\t 1000 kB\n";
  Result<uint64_t> rss = parse_vm_rss_kib(status);
  ASSERT_TRUE(rss.ok()) << rss.error();
  EXPECT_EQ(*rss, 12345U);
}

TEST(ProcessRss, BadTextIsAnErrorNamingVmRss) {
  EXPECT_NE(parse_vm_rss_kib("Name:\tx\n").error().find("VmRSS"), std::string::npos);
  EXPECT_NE(parse_vm_rss_kib("VmRSS:\tlots kB\n").error().find("not a number"), std::string::npos);
  EXPECT_NE(parse_vm_rss_kib("VmRSS:\t12 MB\n").error().find("unit"), std::string::npos);
  EXPECT_FALSE(parse_vm_rss_kib("").ok());
}

TEST(ProcessRss, ReadsThisProcessAndRejectsAMissingOne) {
  Result<uint64_t> self = read_rss_kib();
  ASSERT_TRUE(self.ok()) << self.error();
  EXPECT_GT(*self, 0U);
  // pid_max is at most 2^22 on Linux, so this pid cannot exist.
  Result<uint64_t> missing = read_rss_kib(static_cast<pid_t>(1 << 23));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("/proc/8388608/status"), std::string::npos);
}

}  // namespace
}  // namespace psoloc
