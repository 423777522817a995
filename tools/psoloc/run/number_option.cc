#include "tools/psoloc/run/number_option.h"

#include "core/common/parse_number.h"

namespace psoloc {

CLI::Validator whole_number(uint64_t max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        Result<uint64_t> value = parse_unsigned(text, "value", max);
        return value.ok() ? std::string() : value.error();
      },
      "UINT", "whole number");
}

}  // namespace psoloc
