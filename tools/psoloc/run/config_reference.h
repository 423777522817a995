#pragma once

// The configuration reference, generated from the schema rows and the presets:
// `psoloc config schema` prints it, docs/config.md is its --markdown form.

#include <string>

namespace psoloc {

// One line per key: key, type, unit, range, default per preset, doc.
std::string config_reference_text();
// docs/config.md: a table per section.
std::string config_reference_markdown();

}  // namespace psoloc
