#include "server/http/metrics_writer.h"

#include <fmt/format.h>

#include <cmath>

namespace psoloc {

namespace {

const char* type_name(MetricType type) {
  switch (type) {
    case MetricType::kCounter:
      return "counter";
    case MetricType::kGauge:
      return "gauge";
    case MetricType::kHistogram:
      return "histogram";
  }
  return "untyped";
}

// HELP escapes backslash and newline; label values also the double quote.
std::string escape(const std::string& text, bool quote) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '\\') {
      out += "\\\\";
    } else if (c == '\n') {
      out += "\\n";
    } else if (quote && c == '"') {
      out += "\\\"";
    } else {
      out.push_back(c);
    }
  }
  return out;
}

std::string format_value(double v) {
  if (std::isnan(v)) return "NaN";
  if (std::isinf(v)) return v > 0 ? "+Inf" : "-Inf";
  // Integers (every counter) exactly; others with round-trip precision.
  if (v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{:.0f}", v);
  return fmt::format("{}", v);
}

// {a="1",b="2"} with an optional extra label (le for buckets); "" without labels.
std::string label_text(const MetricLabels& labels, const char* extra_name = nullptr,
                       const std::string& extra_value = {}) {
  if (labels.empty() && extra_name == nullptr) return {};
  std::string out = "{";
  bool first = true;
  for (const auto& [name, value] : labels) {
    if (!first) out += ',';
    first = false;
    out += name + "=\"" + escape(value, true) + '"';
  }
  if (extra_name != nullptr) {
    if (!first) out += ',';
    out += std::string(extra_name) + "=\"" + extra_value + '"';
  }
  out += '}';
  return out;
}

}  // namespace

std::string write_prometheus_text(const std::vector<MetricFamilySnapshot>& families) {
  std::string out;
  for (const MetricFamilySnapshot& family : families) {
    if (family.samples.empty()) continue;  // a family with no series says nothing
    out += fmt::format("# HELP {} {}\n", family.name, escape(family.help, false));
    out += fmt::format("# TYPE {} {}\n", family.name, type_name(family.type));
    for (const auto& sample : family.samples) {
      if (family.type != MetricType::kHistogram) {
        out += family.name + label_text(sample.labels) + ' ' + format_value(sample.value) + '\n';
        continue;
      }
      const Histogram::Snapshot& h = sample.histogram;
      for (size_t i = 0; i < h.cumulative.size(); ++i) {
        const std::string le = i < h.upper_bounds.size() ? format_value(h.upper_bounds[i]) : "+Inf";
        out += family.name + "_bucket" + label_text(sample.labels, "le", le) + ' ' +
               format_value(static_cast<double>(h.cumulative[i])) + '\n';
      }
      out += family.name + "_sum" + label_text(sample.labels) + ' ' + format_value(h.sum) + '\n';
      out += family.name + "_count" + label_text(sample.labels) + ' ' +
             format_value(static_cast<double>(h.count)) + '\n';
    }
  }
  return out;
}

}  // namespace psoloc
