#pragma once

// HttpAuth: the HTTP port's side of --token-file. A request is let in with the
// header "Authorization: Bearer <token>" (scripts, Prometheus) or with the cookie a
// browser got from the login form (POST /login with the token). The cookie holds a
// random login id, not the token, valid for kLoginLifetime or until the server
// restarts; at most kMaxLogins are kept (the oldest is forgotten first).

#include <chrono>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>

namespace psoloc {

class HttpAuth {
 public:
  static constexpr const char* kCookieName = "psoloc_login";
  static constexpr std::chrono::hours kLoginLifetime{12};
  static constexpr size_t kMaxLogins = 1024;

  enum class Verdict { kAllowed, kMissing, kInvalid };

  explicit HttpAuth(std::string token) : token_(std::move(token)) {}
  bool enabled() const { return !token_.empty(); }

  // From the request's Authorization and Cookie header values ("" when absent).
  Verdict check(std::string_view authorization, std::string_view cookie) const;
  // The login form: the cookie value to set when `presented` is the token.
  std::optional<std::string> login(const std::string& presented);

 private:
  using Clock = std::chrono::steady_clock;

  const std::string token_;
  mutable std::mutex mutex_;
  std::map<std::string, Clock::time_point> logins_;  // login id -> expiry
};

// The value of cookie `name` in a Cookie header ("a=1; b=2"), or "".
std::string cookie_value(std::string_view header, std::string_view name);

}  // namespace psoloc
