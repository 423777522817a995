#pragma once

// The report of `psoloc-lab bench link`: report.md (the table of faults first, then
// the latency on the clean, the delayed and the whole run) and faults.csv.

#include <string>

#include "core/common/result.h"
#include "tools/lab/link/link_bench.h"

namespace psoloc {

struct LinkReportContext {
  std::string command;       // how the run was started, for the report's header
  std::string machine_load;  // tools/lab/report/machine_load
  bool quick = false;
};

// The faults as a markdown table (also printed on the terminal).
std::string link_fault_table(const LinkBenchReport& report);

// Writes `dir`/report.md and `dir`/faults.csv; fails naming the file.
Status write_link_report(const std::string& dir, const LinkBenchParams& params,
                         const LinkBenchReport& report, const LinkReportContext& context);

}  // namespace psoloc
