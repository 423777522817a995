#include "server/http/http_auth.h"

#include <algorithm>

#include "server/auth/token_auth.h"
#include "server/session/session_id.h"

namespace psoloc {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

std::string cookie_value(std::string_view header, std::string_view name) {
  size_t start = 0;
  while (start < header.size()) {
    size_t end = header.find(';', start);
    if (end == std::string_view::npos) end = header.size();
    const std::string_view pair = trim(header.substr(start, end - start));
    const size_t eq = pair.find('=');
    if (eq != std::string_view::npos && trim(pair.substr(0, eq)) == name) {
      std::string_view value = trim(pair.substr(eq + 1));
      if (value.size() >= 2 && value.front() == '"' && value.back() == '"') {
        value = value.substr(1, value.size() - 2);
      }
      return std::string(value);
    }
    start = end + 1;
  }
  return {};
}

HttpAuth::Verdict HttpAuth::check(std::string_view authorization, std::string_view cookie) const {
  if (token_.empty()) return Verdict::kAllowed;
  static constexpr std::string_view kBearer = "Bearer ";
  if (!authorization.empty()) {
    if (authorization.substr(0, kBearer.size()) != kBearer) return Verdict::kInvalid;
    const std::string presented(trim(authorization.substr(kBearer.size())));
    return constant_time_equal(presented, token_) ? Verdict::kAllowed : Verdict::kInvalid;
  }
  const std::string login = cookie_value(cookie, kCookieName);
  if (login.empty()) return Verdict::kMissing;
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = logins_.find(login);
  if (it == logins_.end() || it->second < Clock::now()) return Verdict::kInvalid;
  return Verdict::kAllowed;
}

std::optional<std::string> HttpAuth::login(const std::string& presented) {
  if (token_.empty() || !constant_time_equal(presented, token_)) return std::nullopt;
  const Clock::time_point now = Clock::now();
  std::string id = make_session_id();  // 128 random bits, like a session id
  std::lock_guard<std::mutex> lock(mutex_);
  std::erase_if(logins_, [&](const auto& entry) { return entry.second < now; });
  if (logins_.size() >= kMaxLogins) {
    logins_.erase(
        std::min_element(logins_.begin(), logins_.end(),
                         [](const auto& a, const auto& b) { return a.second < b.second; }));
  }
  logins_[id] = now + kLoginLifetime;
  return id;
}

}  // namespace psoloc
