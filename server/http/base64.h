#pragma once

// Base64 (RFC 4648, with padding), for binary data inside JSON (a grid map's PNG).

#include <string>
#include <string_view>

namespace psoloc {

std::string base64_encode(std::string_view bytes);

}  // namespace psoloc
