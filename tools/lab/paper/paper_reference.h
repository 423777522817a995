#pragma once

// PaperReference: the paper's published numbers (docs/results/paper_reference.yaml),
// read at run time so no number in the bench report is typed into the code.

#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "core/common/result.h"

namespace psoloc {

struct ReferenceValue {
  double value = 0.0;
  std::string unit;  // "cm", "deg", "s", "%" or empty
  std::string ref;   // where in the paper, e.g. "Table 2"
};

class PaperReference {
 public:
  // Errors name the file and the key: "paper_reference.yaml: values.table2.x: no value".
  static Result<PaperReference> load(const std::filesystem::path& path);

  std::optional<ReferenceValue> find(const std::string& key) const;
  const std::string& source() const { return source_; }
  const std::filesystem::path& path() const { return path_; }
  size_t size() const { return values_.size(); }

 private:
  std::filesystem::path path_;
  std::string source_;
  std::map<std::string, ReferenceValue> values_;
};

// The repo's docs/results/paper_reference.yaml (via PSOLOC_SOURCE_DIR at build time).
std::filesystem::path default_reference_path();

}  // namespace psoloc
