#pragma once

// The configuration schema: one row per parameter of LocalizerConfig (dotted key,
// type, unit, range, doc and an accessor into the struct). The YAML reader and
// writer, the validator, the wire form, `psoloc config schema` and docs/config.md
// all walk these rows; a parameter is declared here once. Defaults are not typed
// here: they are read through the accessors from the preset functions.

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/common/result.h"
#include "core/localize/localizer_config.h"

namespace psoloc {

enum class ConfigType {
  kNumber,   // double
  kInteger,  // whole number
  kFlag,     // true / false
  kChoice,   // one name of a fixed list
};

std::string to_string(ConfigType type);

// A value of one row, in the row's display unit (degrees for `_deg` keys) or, where
// a function says so, in SI. Integers are int64, except the one unsigned 64-bit
// field (the seed), choices are their name.
using ConfigValue = std::variant<double, int64_t, bool, std::string, uint64_t>;

// Inclusive bounds in SI units, unless the side is open ("> 0"). +-inf: unbounded.
struct ConfigRange {
  double min;
  double max;
  bool min_open = false;
  bool max_open = false;
};

struct ConfigRow {
  std::string key;  // "optimizer.pso.population": the YAML path and the wire key
  ConfigType type = ConfigType::kNumber;
  std::string unit;                  // SI unit of the struct field ("m", "rad", "" = none)
  std::string display_unit;          // unit in YAML, on the wire and in the docs
  double scale = 1.0;                // SI value = display value * scale
  ConfigRange range{};               // SI; numbers and integers
  std::vector<std::string> choices;  // kChoice: every accepted name
  std::string doc;                   // one line
  bool travels = true;               // false: local only (record_swarm), refused on the wire
  bool unsigned64 = false;           // kInteger holding a uint64 (get returns uint64_t)
  // The field's value in SI (a double, an int64, a bool or a choice name).
  std::function<ConfigValue(const LocalizerConfig&)> get;
  // Stores an SI value of the row's type; fails on a wrong type, an unknown choice
  // or an integer the field cannot hold. Ranges are validate()'s job.
  std::function<Status(LocalizerConfig&, const ConfigValue&)> set;
};

// Every row, in the order of the YAML dump.
const std::vector<ConfigRow>& config_schema();
// nullptr for an unknown key.
const ConfigRow* find_config_row(std::string_view key);
// The keys nearest to a mistyped one: "; did you mean a or b?" or "".
std::string config_key_suggestions(std::string_view key);
// Where a user finds every key (the tail of an unknown-key error).
inline constexpr std::string_view kConfigKeysHint = "every key: `psoloc config schema`";

// SI <-> display unit. to_display picks, among the doubles next to si / scale, the
// one with the shortest decimal form that maps back to exactly `si`, so a value
// read from YAML or the wire is written back unchanged.
double to_display(const ConfigRow& row, double si);
double from_display(const ConfigRow& row, double display);
ConfigValue to_display(const ConfigRow& row, const ConfigValue& si);
ConfigValue from_display(const ConfigRow& row, const ConfigValue& display);

// Shortest decimal text that reads back as exactly `value` ("0.8", "1e-06"), whole
// numbers in full ("100000").
std::string format_number(double value);
// A display value as text: numbers as format_number, flags true/false.
std::string format_value(const ConfigValue& value);

}  // namespace psoloc
