#include "core/eval/reference_format.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <vector>

namespace psoloc {
namespace {

constexpr size_t kTumFields = 8;            // t x y z qx qy qz qw
constexpr size_t kReferencePoseFields = 9;  // index t ref_x ref_y ref_theta odom_x.. gfs_t
// |q| of a TUM line's quaternion may differ from 1 by the rounding of its printed
// digits (TUM files carry 4-9 decimals), never by more.
constexpr double kUnitQuaternionTolerance = 1e-3;

const char* const kAccepted =
    "expected TUM (t x y z qx qy qz qw, 8 columns) or the reference-pose table "
    "(scan_index ipc_timestamp ref_x ref_y ref_theta odom_x odom_y odom_theta gfs_timestamp, "
    "9 columns)";

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  std::string word;
  while (in >> word) words.push_back(word);
  return words;
}

bool is_number(const std::string& word, double* value) {
  char* end = nullptr;
  *value = std::strtod(word.c_str(), &end);
  return end != word.c_str() && *end == '\0' && std::isfinite(*value);
}

}  // namespace

const char* to_string(ReferenceFormat format) {
  return format == ReferenceFormat::kTum ? "TUM" : "reference-pose table";
}

Result<ReferenceFormat> detect_reference_format(const std::string& text, const std::string& name) {
  std::istringstream lines(text);
  std::string line;
  size_t number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    const std::vector<std::string> words = words_of(line);
    const std::string where = name + ":" + std::to_string(number) + ": ";
    std::vector<double> values;
    for (const std::string& word : words) {
      double value = 0.0;
      if (!is_number(word, &value)) {
        return make_error(where + "'" + word + "' is not a number; " + kAccepted);
      }
      values.push_back(value);
    }
    if (values.size() == kTumFields) {
      double norm_squared = 0.0;
      for (size_t i = 4; i < kTumFields; ++i) norm_squared += values.at(i) * values.at(i);
      const double norm = std::sqrt(norm_squared);
      if (std::abs(norm - 1.0) > kUnitQuaternionTolerance) {
        return make_error(where + "8 columns but qx qy qz qw is not a unit quaternion (|q| = " +
                          std::to_string(norm) + "); " + kAccepted);
      }
      return ReferenceFormat::kTum;
    }
    if (values.size() == kReferencePoseFields) {
      if (words[0].find_first_not_of("0123456789") != std::string::npos) {
        return make_error(where + "9 columns but the first, the scan index, is '" + words[0] +
                          "'; " + kAccepted);
      }
      return ReferenceFormat::kReferencePoses;
    }
    return make_error(where + std::to_string(words.size()) + " columns; " + kAccepted);
  }
  return make_error(name + ": no poses; " + std::string(kAccepted));
}

Result<ReferenceTrajectory> parse_reference_trajectory(const std::string& text,
                                                       const std::string& name) {
  Result<ReferenceFormat> format = detect_reference_format(text, name);
  if (!format.ok()) return make_error(format.error());
  Result<Trajectory> poses = *format == ReferenceFormat::kTum ? parse_tum_trajectory(text, name)
                                                              : parse_reference_poses(text, name);
  if (!poses.ok()) return make_error(poses.error());
  return ReferenceTrajectory{*format, std::move(poses).value()};
}

Result<ReferenceTrajectory> read_reference_trajectory(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_reference_trajectory(text.str(), path.string());
}

}  // namespace psoloc
