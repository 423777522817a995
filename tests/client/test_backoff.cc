// The reconnect backoff schedule and its validation.
#include "psoloc/client/backoff.h"

#include <gtest/gtest.h>

namespace psoloc::client {
namespace {

using std::chrono::milliseconds;

TEST(Backoff, GrowsGeometricallyAndCaps) {
  BackoffPolicy policy;
  policy.initial_delay = milliseconds(100);
  policy.multiplier = 2.0;
  policy.max_delay = milliseconds(1000);
  EXPECT_EQ(backoff_delay(policy, 0), milliseconds(100));
  EXPECT_EQ(backoff_delay(policy, 1), milliseconds(200));
  EXPECT_EQ(backoff_delay(policy, 2), milliseconds(400));
  EXPECT_EQ(backoff_delay(policy, 3), milliseconds(800));
  EXPECT_EQ(backoff_delay(policy, 4), milliseconds(1000));
  // Huge attempt counts must neither overflow nor exceed the cap.
  EXPECT_EQ(backoff_delay(policy, 100000), milliseconds(1000));
  EXPECT_EQ(backoff_delay(policy, -3), milliseconds(100));
}

TEST(Backoff, MultiplierOneIsConstant) {
  BackoffPolicy policy;
  policy.initial_delay = milliseconds(50);
  policy.multiplier = 1.0;
  EXPECT_EQ(backoff_delay(policy, 0), milliseconds(50));
  EXPECT_EQ(backoff_delay(policy, 9), milliseconds(50));
}

TEST(Backoff, DefaultPolicyIsValidAndBounded) {
  const BackoffPolicy policy;
  EXPECT_TRUE(validate(policy).ok());
  EXPECT_GT(policy.max_attempts, 0);
  EXPECT_LE(backoff_delay(policy, 1000), policy.max_delay);
}

TEST(Backoff, ValidateNamesTheBadField) {
  BackoffPolicy policy;
  policy.multiplier = 0.5;
  Status s = validate(policy);
  EXPECT_EQ(s.code, StatusCode::kInvalidArgument);
  EXPECT_NE(s.message.find("backoff.multiplier"), std::string::npos) << s.message;

  policy = BackoffPolicy();
  policy.max_delay = milliseconds(10);
  policy.initial_delay = milliseconds(20);
  s = validate(policy);
  EXPECT_NE(s.message.find("backoff.max_delay"), std::string::npos) << s.message;

  policy = BackoffPolicy();
  policy.max_attempts = -1;
  s = validate(policy);
  EXPECT_NE(s.message.find("backoff.max_attempts"), std::string::npos) << s.message;
}

}  // namespace
}  // namespace psoloc::client
