#include "server/http/http_auth.h"

#include <gtest/gtest.h>

namespace psoloc {
namespace {

using Verdict = HttpAuth::Verdict;

TEST(HttpAuth, WithoutATokenEverythingIsAllowed) {
  HttpAuth auth("");
  EXPECT_FALSE(auth.enabled());
  EXPECT_EQ(auth.check("", ""), Verdict::kAllowed);
  EXPECT_FALSE(auth.login("anything").has_value());
}

TEST(HttpAuth, AcceptsTheBearerTokenOnly) {
  HttpAuth auth("s3cret");
  EXPECT_EQ(auth.check("Bearer s3cret", ""), Verdict::kAllowed);
  EXPECT_EQ(auth.check("", ""), Verdict::kMissing);
  EXPECT_EQ(auth.check("Bearer s3cre", ""), Verdict::kInvalid);
  EXPECT_EQ(auth.check("Bearer s3cret2", ""), Verdict::kInvalid);
  EXPECT_EQ(auth.check("Basic s3cret", ""), Verdict::kInvalid);
  EXPECT_EQ(auth.check("s3cret", ""), Verdict::kInvalid);
}

TEST(HttpAuth, TheLoginFormIssuesACookieThatIsNotTheToken) {
  HttpAuth auth("s3cret");
  EXPECT_FALSE(auth.login("wrong").has_value());
  std::optional<std::string> cookie = auth.login("s3cret");
  ASSERT_TRUE(cookie.has_value());
  EXPECT_EQ(cookie->find("s3cret"), std::string::npos);
  EXPECT_EQ(cookie->size(), 32U);
  const std::string header = "theme=dark; " + std::string(HttpAuth::kCookieName) + "=" + *cookie;
  EXPECT_EQ(auth.check("", header), Verdict::kAllowed);
  EXPECT_EQ(auth.check("", std::string(HttpAuth::kCookieName) + "=0123"), Verdict::kInvalid);
  // A second login is another cookie; both stay valid.
  std::optional<std::string> second = auth.login("s3cret");
  ASSERT_TRUE(second.has_value());
  EXPECT_NE(*second, *cookie);
  EXPECT_EQ(auth.check("", header), Verdict::kAllowed);
}

TEST(HttpAuth, KeepsAtMostMaxLoginsForgettingTheOldest) {
  HttpAuth auth("t");
  const std::string first = *auth.login("t");
  for (size_t i = 0; i < HttpAuth::kMaxLogins; ++i) ASSERT_TRUE(auth.login("t").has_value());
  EXPECT_EQ(auth.check("", std::string(HttpAuth::kCookieName) + "=" + first), Verdict::kInvalid);
}

TEST(CookieValue, FindsTheNamedCookie) {
  EXPECT_EQ(cookie_value("a=1; b=2;c=3", "b"), "2");
  EXPECT_EQ(cookie_value("a=1; b=2;c=3", "c"), "3");
  EXPECT_EQ(cookie_value("a=\"quoted\"", "a"), "quoted");
  EXPECT_EQ(cookie_value("ab=1", "a"), "");
  EXPECT_EQ(cookie_value("", "a"), "");
}

}  // namespace
}  // namespace psoloc
