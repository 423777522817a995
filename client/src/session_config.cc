#include "psoloc/client/session_config.h"

#include <fstream>
#include <sstream>

namespace psoloc::client {

StatusOr<SessionConfig> SessionConfig::from_yaml_file(const std::string& path, std::string preset) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return make_status(StatusCode::kNotFound,
                       path + ": cannot open (expected a psoloc config YAML)");
  }
  std::ostringstream text;
  text << in.rdbuf();
  SessionConfig config(std::move(preset));
  config.yaml(text.str(), path);
  return config;
}

}  // namespace psoloc::client
