#include "server/http/request_target.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

TEST(RequestTarget, SplitsAndDecodesSegmentsAndKeepsTheQuery) {
  Result<RequestTarget> t = parse_request_target("/api/v1/maps/my%2Dmap?x=1&y=%20");
  ASSERT_TRUE(t.ok()) << t.error();
  EXPECT_EQ(t->segments, (std::vector<std::string>{"api", "v1", "maps", "my-map"}));
  EXPECT_EQ(t->query, "x=1&y=%20");
  Result<RequestTarget> root = parse_request_target("/");
  ASSERT_TRUE(root.ok());
  EXPECT_TRUE(root->segments.empty());
  Result<RequestTarget> trailing = parse_request_target("/api/v1/maps/");
  ASSERT_TRUE(trailing.ok());
  EXPECT_EQ(trailing->segments.size(), 3U);
}

TEST(RequestTarget, RefusesWhatARouterShouldNeverSee) {
  const std::pair<const char*, const char*> cases[] = {
      {"", "must start with '/'"},      {"http://x/", "must start with '/'"},
      {"*", "must start with '/'"},     {"/a/../b", "'..' segment"},
      {"/a/%2e%2e/b", "'..' segment"},  {"/./a", "'.' segment"},
      {"/a//b", "empty segment"},       {"/a/%2Fb", "encoded '/'"},
      {"/a/%00", "control character"},  {"/a/%0a", "control character"},
      {"/a/%zz", "malformed %-escape"}, {"/a/%4", "malformed %-escape"},
      {"/a%", "malformed %-escape"},
  };
  for (const auto& [target, why] : cases) {
    Result<RequestTarget> t = parse_request_target(target);
    ASSERT_FALSE(t.ok()) << target;
    EXPECT_NE(t.error().find(why), std::string::npos) << target << ": " << t.error();
  }
}

TEST(RequestTarget, ErrorsEchoAShortPrintableTarget) {
  Result<RequestTarget> t = parse_request_target("/" + std::string(500, 'a') + "/%zz");
  ASSERT_FALSE(t.ok());
  EXPECT_LT(t.error().size(), 150U);
  Result<RequestTarget> c = parse_request_target("/a\x01/..");
  ASSERT_FALSE(c.ok());
  EXPECT_EQ(c.error().find('\x01'), std::string::npos);
}

TEST(FormValue, DecodesUrlEncodedFields) {
  EXPECT_EQ(form_value("a=1&token=s%2Fe+cret&b=2", "token"), "s/e cret");
  EXPECT_EQ(form_value("token=", "token"), "");
  EXPECT_EQ(form_value("tok=1", "token"), "");
  EXPECT_EQ(form_value("token=%zz", "token"), "");
  EXPECT_EQ(form_value("", "token"), "");
}

}  // namespace
}  // namespace psoloc
