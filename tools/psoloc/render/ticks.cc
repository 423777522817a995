#include "tools/psoloc/render/ticks.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace psoloc {

double nice_step(double lo, double hi, int target) {
  const double span = hi - lo;
  if (!(span > 0.0) || !std::isfinite(span)) return 1.0;
  const double raw = span / std::max(1, target);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double nice = fraction < 1.5 ? 1.0 : fraction < 3.5 ? 2.0 : fraction < 7.5 ? 5.0 : 10.0;
  return nice * magnitude;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || !(hi > lo)) return {lo, hi};
  double step = nice_step(lo, hi, target);
  std::vector<double> ticks;
  for (int attempt = 0; attempt < 3; ++attempt) {
    ticks.clear();
    const double eps = 1e-9 * step;
    for (double k = std::ceil((lo - eps) / step); k * step <= hi + eps; k += 1.0) {
      const double v = k * step;
      ticks.push_back(std::abs(v) < eps ? 0.0 : v);
    }
    if (ticks.size() >= 2) break;
    step = nice_step(lo, hi, target * 2 + 2);
  }
  if (ticks.size() < 2) ticks = {lo, hi};
  return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
  if (!(lo > 0.0) || !(hi > lo) || !std::isfinite(hi)) return {};
  const int first = static_cast<int>(std::ceil(std::log10(lo) - 1e-9));
  const int last = static_cast<int>(std::floor(std::log10(hi) + 1e-9));
  const bool few_decades = std::log10(hi / lo) < 3.0;
  std::vector<double> ticks;
  for (int e = first - 1; e <= last; ++e) {
    const double decade = std::pow(10.0, e);
    for (const double m : {1.0, 2.0, 5.0}) {
      if (m != 1.0 && !few_decades) continue;
      const double v = m * decade;
      if (v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9)) ticks.push_back(v);
    }
  }
  if (ticks.size() < 2) {
    // Less than a decade with at most one 1-2-5 value inside: linear round ticks.
    ticks.clear();
    for (const double v : nice_ticks(lo, hi, 4)) {
      if (v > 0.0) ticks.push_back(v);
    }
  }
  std::sort(ticks.begin(), ticks.end());
  return ticks;
}

std::string tick_label(double value, double step) {
  char buffer[32];
  if (value != 0.0 && std::abs(value) < 1e-3) {
    std::snprintf(buffer, sizeof buffer, "%.0e", value);
    return buffer;
  }
  const double s = std::abs(step) > 0.0 ? std::abs(step) : std::abs(value);
  int decimals = 0;
  while (decimals < 6 &&
         std::abs(s * std::pow(10.0, decimals) - std::round(s * std::pow(10.0, decimals))) > 1e-6) {
    ++decimals;
  }
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  return buffer;
}

}  // namespace psoloc
