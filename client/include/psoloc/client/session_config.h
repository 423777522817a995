#pragma once

// SessionConfig: what Client::create_session runs, as a preset plus key overrides.
// The keys, their types, units and ranges are the server's configuration schema,
// the same as in a psoloc config YAML (`psoloc config schema`, docs/config.md):
//
//   SessionConfig config("building");
//   config.integer("optimizer.pso.population", 60).number("alm.max_rotation_error_deg", 10);
//
// A psoloc config YAML (what `psoloc localize --config FILE` reads) can ride along
// as text: the server reads it with the CLI's reader over the preset, before the
// typed fields and key overrides, so a robot uses the same file as the lab:
//
//   StatusOr<SessionConfig> config = SessionConfig::from_yaml_file("robot.yaml", "default");
//
// The SDK does not check keys or ranges (it does not link the server's core): the
// server validates them and refuses an unknown key or a bad value with
// INVALID_ARGUMENT naming it, e.g. "config.overrides[0]: unknown key ...", or
// "config.yaml: robot.yaml: optimizer.pso.population: expected an integer".

#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "psoloc/client/status.h"
#include "psoloc/client/types.h"

namespace psoloc::client {

class SessionConfig {
 public:
  // A value in the key's display unit (degrees for `*_deg` keys, metres for `*_m`).
  using Value = std::variant<double, int64_t, bool, std::string>;
  struct Override {
    std::string key;
    Value value;
  };

  SessionConfig() = default;  // the server's default preset
  // "default", "paper" or "building".
  explicit SessionConfig(std::string preset) : preset_(std::move(preset)) {}

  // Set one key; a key set again replaces its earlier value.
  SessionConfig& number(const std::string& key, double value) { return set(key, value); }
  SessionConfig& integer(const std::string& key, int64_t value) { return set(key, value); }
  SessionConfig& flag(const std::string& key, bool value) { return set(key, value); }
  SessionConfig& choice(const std::string& key, std::string name) {
    return set(key, std::move(name));
  }
  // The typed fields of the wire form.
  SessionConfig& optimizer(std::string name) {  // "pso", "ga", "geo", "odometry", "mcl"
    optimizer_ = std::move(name);
    return *this;
  }
  SessionConfig& seed(uint64_t seed) {
    seed_ = seed;
    return *this;
  }
  SessionConfig& initial_pose(const Pose2& pose) {  // map frame
    initial_pose_ = pose;
    return *this;
  }

  // A config YAML's text; `name` (its file) names it in the server's errors.
  SessionConfig& yaml(std::string text, std::string name = "config.yaml") {
    yaml_ = std::move(text);
    yaml_name_ = std::move(name);
    return *this;
  }
  // The preset plus the file's text. NOT_FOUND naming the file when it cannot be read.
  static StatusOr<SessionConfig> from_yaml_file(const std::string& path, std::string preset = "");

  const std::string& preset() const { return preset_; }
  const std::string& yaml() const { return yaml_; }
  const std::string& yaml_name() const { return yaml_name_; }
  const std::string& optimizer() const { return optimizer_; }
  const std::optional<uint64_t>& seed() const { return seed_; }
  const std::optional<Pose2>& initial_pose() const { return initial_pose_; }
  const std::vector<Override>& overrides() const { return overrides_; }

 private:
  SessionConfig& set(const std::string& key, Value value) {
    for (Override& o : overrides_) {
      if (o.key == key) {
        o.value = std::move(value);
        return *this;
      }
    }
    overrides_.push_back({key, std::move(value)});
    return *this;
  }

  std::string preset_;
  std::string yaml_;
  std::string yaml_name_;
  std::string optimizer_;
  std::optional<uint64_t> seed_;
  std::optional<Pose2> initial_pose_;
  std::vector<Override> overrides_;
};

}  // namespace psoloc::client
