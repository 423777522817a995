#include "core/common/host_port.h"

#include "core/common/parse_number.h"

namespace psoloc {

std::string HostPort::to_string() const {
  // Appended piecewise: GCC 12 reports a false -Wrestrict on "[" + host + "]".
  const bool ipv6 = host.find(':') != std::string::npos;
  std::string text;
  if (ipv6) text.push_back('[');
  text.append(host);
  if (ipv6) text.push_back(']');
  text.push_back(':');
  text.append(std::to_string(port));
  return text;
}

Result<HostPort> parse_host_port(std::string_view text, const std::string& flag,
                                 std::optional<uint16_t> default_port) {
  // Built piecewise: GCC 12 reports a false -Wrestrict on "'" + std::string(text).
  std::string quoted(1, '\'');
  quoted.append(text);
  quoted.push_back('\'');
  if (text.empty()) return make_error(flag + ": empty address, expected host:port");
  HostPort out;
  std::string_view port_text;
  bool has_port = false;
  if (text.front() == '[') {
    const size_t close = text.find(']');
    if (close == std::string_view::npos) {
      return make_error(flag + ": " + quoted + " has '[' without ']'");
    }
    out.host = std::string(text.substr(1, close - 1));
    const std::string_view rest = text.substr(close + 1);
    if (!rest.empty()) {
      if (rest.front() != ':') {
        return make_error(flag + ": " + quoted + " has text after ']' that is not :port");
      }
      port_text = rest.substr(1);
      has_port = true;
    }
  } else {
    const size_t colon = text.rfind(':');
    if (colon != std::string_view::npos && text.find(':') != colon) {
      return make_error(flag + ": " + quoted +
                        " has several ':'; write an IPv6 host in brackets, e.g. [::1]:" +
                        std::to_string(kDefaultServerPort));
    }
    out.host = std::string(text.substr(0, colon));
    if (colon != std::string_view::npos) {
      port_text = text.substr(colon + 1);
      has_port = true;
    }
  }
  if (out.host.empty()) return make_error(flag + ": " + quoted + " has no host");
  if (out.host.find_first_of(" \t/") != std::string::npos) {
    return make_error(flag + ": " + quoted + " is not host:port");
  }
  if (!has_port) {
    if (!default_port) return make_error(flag + ": " + quoted + " has no port, expected host:port");
    out.port = *default_port;
    return out;
  }
  Result<uint64_t> port = parse_unsigned(port_text, "port", 65535);
  if (!port.ok()) {
    const bool digits =
        !port_text.empty() && port_text.find_first_not_of("0123456789") == std::string_view::npos;
    return make_error(flag + ": port '" + std::string(port_text) + "' of " + quoted +
                      (digits ? " is out of range 0-65535" : " is not a number in 0-65535"));
  }
  out.port = static_cast<uint16_t>(*port);
  return out;
}

std::string with_port(std::string_view listen, uint16_t port) {
  Result<HostPort> parsed = parse_host_port(listen, "address", port);
  HostPort out = parsed.ok() ? *parsed : HostPort{std::string(listen), port};
  out.port = port;
  return out.to_string();
}

}  // namespace psoloc
