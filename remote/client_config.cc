#include "remote/client_config.h"

#include "core/config/config_presets.h"

namespace psoloc {

client::SessionConfig to_client(const LocalizerConfig& config) {
  const PresetOverrides overrides = closest_preset_overrides(config);
  client::SessionConfig out(overrides.preset);
  for (const auto& [row, value] : overrides.values) {
    if (const double* d = std::get_if<double>(&value)) {
      out.number(row->key, *d);
    } else if (const int64_t* i = std::get_if<int64_t>(&value)) {
      out.integer(row->key, *i);
    } else if (const bool* b = std::get_if<bool>(&value)) {
      out.flag(row->key, *b);
    } else if (const uint64_t* seed = std::get_if<uint64_t>(&value)) {
      out.seed(*seed);  // the one unsigned 64-bit key travels typed
    } else {
      out.choice(row->key, std::get<std::string>(value));
    }
  }
  return out;
}

}  // namespace psoloc
