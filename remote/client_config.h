#pragma once

// A core LocalizerConfig as the SDK's SessionConfig: its closest preset plus the
// schema rows that differ from it (core/config/config_presets.h), so a server
// session runs exactly the configuration of an offline run.

#include "core/localize/localizer_config.h"
#include "psoloc/client/session_config.h"

namespace psoloc {

client::SessionConfig to_client(const LocalizerConfig& config);

}  // namespace psoloc
