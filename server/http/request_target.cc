#include "server/http/request_target.h"

#include <optional>

namespace psoloc {

namespace {

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

// Percent-decodes; nullopt on a truncated or non-hex escape.
std::optional<std::string> percent_decode(std::string_view text, bool plus_is_space) {
  std::string out;
  out.reserve(text.size());
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '%') {
      if (i + 2 >= text.size()) return std::nullopt;
      const int hi = hex_digit(text[i + 1]);
      const int lo = hex_digit(text[i + 2]);
      if (hi < 0 || lo < 0) return std::nullopt;
      out.push_back(static_cast<char>(hi * 16 + lo));
      i += 2;
    } else if (plus_is_space && c == '+') {
      out.push_back(' ');
    } else {
      out.push_back(c);
    }
  }
  return out;
}

Error bad_path(std::string_view target, const std::string& why) {
  // The target is echoed truncated, so a huge one does not make a huge message.
  std::string shown(target.substr(0, 80));
  for (char& c : shown) {
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  }
  return make_error("bad path '" + shown + (target.size() > 80 ? "...'" : "'") + ": " + why);
}

}  // namespace

Result<RequestTarget> parse_request_target(std::string_view target) {
  if (target.empty() || target.front() != '/') return bad_path(target, "must start with '/'");
  RequestTarget out;
  const size_t question = target.find('?');
  std::string_view path = target.substr(0, question);
  if (question != std::string_view::npos) out.query = std::string(target.substr(question + 1));
  path.remove_prefix(1);
  if (path.empty()) return out;
  size_t start = 0;
  while (true) {
    const size_t slash = path.find('/', start);
    const std::string_view raw = path.substr(
        start, slash == std::string_view::npos ? std::string_view::npos : slash - start);
    const bool last = slash == std::string_view::npos;
    if (raw.empty()) {
      if (last) break;  // one trailing '/' is accepted: "/api/v1/maps/"
      return bad_path(target, "empty segment");
    }
    std::optional<std::string> segment = percent_decode(raw, false);
    if (!segment.has_value()) return bad_path(target, "malformed %-escape");
    for (const char c : *segment) {
      if (c == '/') return bad_path(target, "encoded '/' in a segment");
      if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
        return bad_path(target, "control character");
      }
    }
    if (*segment == "." || *segment == "..") return bad_path(target, "'" + *segment + "' segment");
    out.segments.push_back(std::move(*segment));
    if (last) break;
    start = slash + 1;
  }
  return out;
}

std::string form_value(std::string_view body, std::string_view name) {
  size_t start = 0;
  while (start <= body.size()) {
    const size_t amp = body.find('&', start);
    const std::string_view pair =
        body.substr(start, amp == std::string_view::npos ? std::string_view::npos : amp - start);
    const size_t eq = pair.find('=');
    if (eq != std::string_view::npos) {
      std::optional<std::string> key = percent_decode(pair.substr(0, eq), true);
      if (key.has_value() && *key == name) {
        std::optional<std::string> value = percent_decode(pair.substr(eq + 1), true);
        return value.value_or(std::string());
      }
    }
    if (amp == std::string_view::npos) break;
    start = amp + 1;
  }
  return {};
}

}  // namespace psoloc
