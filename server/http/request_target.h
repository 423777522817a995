#pragma once

// RequestTarget: an HTTP request-target in origin form ("/api/v1/maps/intel?x=1")
// split into percent-decoded path segments and the raw query. Anything a router
// should never see is refused here: not starting with '/', a bad %-escape, a decoded
// '/', NUL or control character, "." and ".." segments, an empty segment ("a//b").

#include <string>
#include <string_view>
#include <vector>

#include "core/common/result.h"

namespace psoloc {

struct RequestTarget {
  std::vector<std::string> segments;  // "/" -> {}, "/api/v1/maps" -> {"api", "v1", "maps"}
  std::string query;                  // after '?', not decoded
};

// The error says what is wrong, e.g. "bad path '/a/../b': '..' segment".
Result<RequestTarget> parse_request_target(std::string_view target);

// application/x-www-form-urlencoded (a login form's body): the value of `name`, decoded
// ('+' is a space); empty when absent or malformed.
std::string form_value(std::string_view body, std::string_view name);

}  // namespace psoloc
