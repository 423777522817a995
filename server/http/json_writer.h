#pragma once

// JsonWriter: builds one JSON document into a string, appending as it goes (no tree),
// for the HTTP API and the estimate stream. Commas are placed by the writer; keys and
// strings are escaped (RFC 8259); a non-finite number becomes null, as JSON has none.
// Misuse (a value where a key is due, unbalanced ends) is caught by assert.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace psoloc {

class JsonWriter {
 public:
  // Doubles are written with this many digits after the point (trailing zeros dropped):
  // 6 gives micrometres for metres, enough for every quantity the API carries.
  explicit JsonWriter(int decimals = 6) : decimals_(decimals) {}

  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view name);

  JsonWriter& value(std::string_view text);
  JsonWriter& value(const char* text) { return value(std::string_view(text)); }
  JsonWriter& value(const std::string& text) { return value(std::string_view(text)); }
  JsonWriter& value(bool flag);
  JsonWriter& value(double number);
  JsonWriter& value(int64_t number);
  JsonWriter& value(uint64_t number);
  JsonWriter& value(int number) { return value(static_cast<int64_t>(number)); }
  JsonWriter& value(unsigned number) { return value(static_cast<uint64_t>(number)); }
  JsonWriter& null();
  // A double with `decimals` digits after the point instead of the writer's default
  // (scan endpoints at millimetres keep the stream small).
  JsonWriter& value(double number, int decimals);
  // Text that already is valid JSON (a cached sub-document).
  JsonWriter& raw(std::string_view json);

  // key(name).value(v) in one call.
  template <typename T>
  JsonWriter& field(std::string_view name, const T& v) {
    key(name);
    return value(v);
  }

  const std::string& str() const { return out_; }
  std::string take() { return std::move(out_); }

 private:
  void before_value();

  std::string out_;
  int decimals_;
  // One entry per open container: true while it has no element yet.
  std::vector<bool> first_;
  bool after_key_ = false;
};

// The escaped form of `text` as a JSON string, quotes included.
std::string json_quote(std::string_view text);

}  // namespace psoloc
