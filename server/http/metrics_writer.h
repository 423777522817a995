#pragma once

// The Prometheus text exposition format (version 0.0.4) of a metrics snapshot:
// "# HELP" and "# TYPE" per family, one line per sample, histograms as cumulative
// _bucket{le=...} lines ending at le="+Inf", then _sum and _count. Help text and
// label values are escaped as the format requires.

#include <string>
#include <vector>

#include "server/http/metrics_registry.h"

namespace psoloc {

inline constexpr const char* kPrometheusContentType = "text/plain; version=0.0.4; charset=utf-8";

std::string write_prometheus_text(const std::vector<MetricFamilySnapshot>& families);

}  // namespace psoloc
