#pragma once

// Resident set size of a process, from /proc/<pid>/status (VmRSS), for the soak.

#include <sys/types.h>
#include <cstdint>
#include <string_view>

#include "core/common/result.h"

namespace psoloc {

// The VmRSS line of a /proc/<pid>/status text, in KiB ("VmRSS:   12345 kB").
Result<uint64_t> parse_vm_rss_kib(std::string_view status_text);

// VmRSS of `pid` (0 = this process), KiB. Fails naming the file when it cannot be read.
Result<uint64_t> read_rss_kib(pid_t pid = 0);

}  // namespace psoloc
