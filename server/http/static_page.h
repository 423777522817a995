#pragma once

// The operator's web page and the login form, embedded in the binary at build time
// from server/http/page/*.html (see server/CMakeLists.txt): one self-contained file
// each, HTML with its CSS and JS inline, no CDN and no build step.

#include <string_view>

namespace psoloc {

std::string_view index_page();  // GET /
std::string_view login_page();  // GET /login

}  // namespace psoloc
