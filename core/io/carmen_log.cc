#include "core/io/carmen_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>

#include "core/io/compressed_input.h"
#include "rules/scan_rules.h"

namespace psoloc {
namespace {

// TRUEPOS records attach to the scan whose timestamp is nearest, within this.
constexpr double kTruePosToleranceSeconds = 1e-3;

// Message pieces built by appending (GCC 12 -Wrestrict misfires on "lit" + string).
std::string quoted(std::string_view text) {
  std::string s;
  s.reserve(text.size() + 2);
  s.push_back('\'');
  s.append(text);
  s.push_back('\'');
  return s;
}

// kMaxLaserRangeM (core/scan/scan.h) as error messages print it.
constexpr const char* kMaxRangeText = "100000";
static_assert(kMaxLaserRangeM == 1.0e5, "update kMaxRangeText");

std::string numbered(std::string_view prefix, size_t i) {
  std::string s(prefix);
  s.append(std::to_string(i));
  return s;
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }

// Splits a line into whitespace-separated tokens (reusing `tokens`' storage).
void tokenize(std::string_view line, std::vector<std::string_view>& tokens) {
  tokens.clear();
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_space(line[i])) ++i;
    const size_t start = i;
    while (i < line.size() && !is_space(line[i])) ++i;
    if (i > start) tokens.push_back(line.substr(start, i - start));
  }
}

// Parses the fields of one record; the first error wins and carries file:line.
class LineParser {
 public:
  LineParser(const std::string& name, size_t line, std::string_view record,
             const std::vector<std::string_view>& tokens)
      : name_(name), line_(line), record_(record), tokens_(tokens) {}

  size_t size() const { return tokens_.size(); }
  bool failed() const { return !error_.empty(); }
  const std::string& error() const { return error_; }

  void fail(const std::string& message) {
    if (error_.empty()) {
      error_ = name_ + ":" + std::to_string(line_) + ": " + std::string(record_) + ": " + message;
    }
  }

  void fail_field(std::string_view field, const std::string& problem) {
    // "<file>:<line>: FLASER field r_37: 'abc' is not a number"
    if (error_.empty()) {
      error_ = name_ + ":" + std::to_string(line_) + ": " + std::string(record_) + " field " +
               std::string(field) + ": " + problem;
    }
  }

  double number(size_t index, std::string_view field) {
    if (failed()) return 0.0;
    std::string_view text = tokens_[index];
    if (!text.empty() && text.front() == '+') text.remove_prefix(1);  // from_chars rejects '+'
    double value = 0.0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) {
      fail_field(field, quoted(tokens_[index]) + " is not a number");
    }
    return value;
  }

  // A finite number (poses, timestamps, angles).
  double finite(size_t index, std::string_view field) {
    const double value = number(index, field);
    if (!failed() && !std::isfinite(value)) {
      fail_field(field, quoted(tokens_[index]) + " is not finite");
    }
    return value;
  }

  // A count in [0, kMaxCount].
  size_t count(size_t index, std::string_view field) {
    if (failed()) return 0;
    constexpr size_t kMaxCount = 1000000;
    const std::string_view text = tokens_[index];
    size_t value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size() || value > kMaxCount) {
      fail_field(field, quoted(text) + " is not a count (0.." + std::to_string(kMaxCount) + ")");
    }
    return value;
  }

  // Ranges are stored as float; name is "r_<i>" with i 1-based.
  void ranges(size_t first, size_t n, std::vector<float>& out) {
    out.resize(n);
    for (size_t i = 0; i < n && !failed(); ++i) {
      std::string_view text = tokens_[first + i];
      if (!text.empty() && text.front() == '+') text.remove_prefix(1);
      double value = 0.0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (ec != std::errc() || end != text.data() + text.size()) {
        fail_field(numbered("r_", i + 1), quoted(tokens_[first + i]) + " is not a number");
      } else if (std::isfinite(value) && value > kMaxLaserRangeM) {
        // FLASER's range_max is the log's largest reading: one corrupt reading
        // would make every scan of the log invalid (fuzz_carmen_log found it).
        fail_field(numbered("r_", i + 1),
                   quoted(tokens_[first + i]) + " m is beyond " + kMaxRangeText + " m");
      } else if (!scan_rules::is_legal_reading(static_cast<float>(value))) {
        // A negative reading is no CARMEN convention (no public log has one) and
        // validate() refuses it: the line is malformed (fuzz_carmen_log found it).
        fail_field(
            numbered("r_", i + 1),
            quoted(tokens_[first + i]) + " is negative, must be >= 0 (nan or inf mean no return)");
      }
      out[i] = static_cast<float>(value);
    }
  }

  Pose2 pose(size_t first, std::string_view prefix) {
    const std::string p(prefix);
    const double x = finite(first, p + "x");
    const double y = finite(first + 1, p + "y");
    const double theta = finite(first + 2, p + "theta");
    return {x, y, normalize_angle(theta)};
  }

 private:
  const std::string& name_;
  size_t line_;
  std::string_view record_;
  const std::vector<std::string_view>& tokens_;
  std::string error_;
};

struct TruePos {
  double timestamp_s;
  Pose2 pose;
};

// FLASER beam geometry: first beam at -90 deg. n = 180 and 360 cover [-90, 90)
// (increment pi/n); n = 181 and 361, and any other n, cover [-90, 90] inclusive
// (pi/(n-1)), the common convention (see shared/data/README.md section 2).
double flaser_increment(size_t n) {
  if (n == 180 || n == 360) return kPi / static_cast<double>(n);
  if (n <= 1) return kPi;  // a single beam: any positive increment
  return kPi / static_cast<double>(n - 1);
}

class Parser {
 public:
  Parser(const std::string& name, const CarmenReadOptions& options)
      : name_(name), options_(options) {}

  // Returns false when the line ended the parse (error or max_scans reached).
  bool line(std::string_view text, size_t line_number) {
    tokenize(text, tokens_);
    if (tokens_.empty() || tokens_[0].front() == '#') return true;
    const std::string_view record = tokens_[0];
    if (record == "ODOM") return odom(line_number);
    if (record == "FLASER") return flaser(line_number);
    if (record == "ROBOTLASER1") return robotlaser(line_number);
    if (record == "TRUEPOS") return truepos(line_number);
    last_was_robotlaser_ = false;
    if (first_other_line_ == 0) {
      first_other_line_ = line_number;
      first_other_record_ = std::string(record.substr(0, 24));
    }
    return true;  // PARAM, NEFF, SYNC, RLASER, ... are not used
  }

  // Why a log gave no scan, naming the file and what was expected: an empty file
  // or one of another format (a TUM trajectory's lines start with a number).
  std::string no_scans_error(size_t lines) const {
    const std::string expected = "expected a CARMEN log with FLASER or ROBOTLASER1 laser records";
    if (lines == 0 && log_.odometry_records == 0 && first_other_line_ == 0) {
      return name_ + ": empty, " + expected;
    }
    std::string error = name_ + ": no laser scans, " + expected;
    if (first_other_line_ != 0 && log_.odometry_records == 0) {
      error += "; line " + std::to_string(first_other_line_) + " starts with '" +
               first_other_record_ + "', not a CARMEN record name (is it another format?)";
    }
    return error;
  }

  const std::string& error() const { return error_; }
  bool stopped_at_limit() const { return stopped_at_limit_; }

  CarmenLog finish() {
    if (!flaser_scans_.empty()) {
      double range_max = options_.flaser_range_max_m;
      if (range_max <= 0.0) {
        range_max = max_flaser_reading_;
        // A log whose readings are all <= range_min keeps a valid (empty) laser.
        if (range_max <= options_.flaser_range_min_m) range_max = options_.flaser_range_min_m + 1.0;
      }
      for (const size_t index : flaser_scans_) {
        log_.scans[index].scan.lasers[0].range_max_m = range_max;
      }
    }
    attach_true_poses();
    return std::move(log_);
  }

 private:
  bool fail(LineParser& p) {
    error_ = p.error();
    return false;
  }

  // Field count check. `min_fields` runs through the ipc timestamp; host and logger
  // timestamp may be missing; extra trailing fields are not allowed.
  bool check_fields(LineParser& p, size_t min_fields, size_t full_fields, const std::string& what) {
    if (p.size() < min_fields || p.size() > full_fields) {
      p.fail("expected " + std::to_string(full_fields) + " fields" + what + ", got " +
             std::to_string(p.size()));
      return false;
    }
    return true;
  }

  bool at_scan_limit() {
    if (options_.max_scans > 0 && log_.scans.size() >= options_.max_scans) {
      stopped_at_limit_ = true;
      return true;
    }
    return false;
  }

  bool odom(size_t line_number) {
    last_was_robotlaser_ = false;
    LineParser p(name_, line_number, "ODOM", tokens_);
    // ODOM x y theta tv rv accel ts host logger_ts
    if (!check_fields(p, 8, 10, "")) return fail(p);
    p.pose(1, "");
    for (size_t i = 4; i <= 6; ++i) p.number(i, i == 4 ? "tv" : (i == 5 ? "rv" : "accel"));
    p.finite(7, "ipc_timestamp");
    if (p.failed()) return fail(p);
    ++log_.odometry_records;
    return true;
  }

  bool flaser(size_t line_number) {
    last_was_robotlaser_ = false;
    LineParser p(name_, line_number, "FLASER", tokens_);
    // FLASER n r1..rn x y theta odom_x odom_y odom_theta ts host logger_ts
    if (p.size() < 2) {
      p.fail("missing field n");
      return fail(p);
    }
    const size_t n = p.count(1, "n");
    if (!p.failed() && n == 0) p.fail_field("n", "must be >= 1");
    if (p.failed()) return fail(p);
    if (!check_fields(p, n + 9, n + 11, " for n=" + std::to_string(n))) return fail(p);
    if (at_scan_limit()) return false;

    LogScan entry;
    Laser laser;
    p.ranges(2, n, laser.ranges_m);
    p.pose(n + 2, "");
    entry.odometry = p.pose(n + 5, "odom_");
    entry.timestamp_s = p.finite(n + 8, "ipc_timestamp");
    if (p.failed()) return fail(p);
    for (const float r : laser.ranges_m) {
      if (std::isfinite(r)) max_flaser_reading_ = std::max(max_flaser_reading_, double{r});
    }
    laser.angle_min_rad = -kPi / 2.0;
    laser.angle_increment_rad = flaser_increment(n);
    laser.range_min_m = options_.flaser_range_min_m;
    laser.range_max_m = 0.0;  // set in finish()
    entry.scan.lasers.push_back(std::move(laser));
    flaser_scans_.push_back(log_.scans.size());
    add_scan(std::move(entry), line_number);
    return true;
  }

  bool robotlaser(size_t line_number) {
    LineParser p(name_, line_number, "ROBOTLASER1", tokens_);
    // ROBOTLASER1 laser_type start_angle fov angular_res max_range accuracy
    //   remission_mode n r1..rn n_remissions [remissions] laser_x laser_y laser_theta
    //   robot_x robot_y robot_theta tv rv fwd_safety side_safety turn_axis ts host logger_ts
    if (p.size() < 9) {
      p.fail("expected at least 9 fields, got " + std::to_string(p.size()));
      return fail(p);
    }
    p.number(1, "laser_type");
    const double start_angle = p.finite(2, "start_angle");
    p.number(3, "fov");
    const double angular_res = p.finite(4, "angular_res");
    const double max_range = p.finite(5, "max_range");
    p.number(6, "accuracy");
    p.number(7, "remission_mode");
    const size_t n = p.count(8, "n");
    if (p.failed()) return fail(p);
    if (p.size() < 10 + n) {
      p.fail("expected " + std::to_string(10 + n) + " fields through n_remissions for n=" +
             std::to_string(n) + ", got " + std::to_string(p.size()));
      return fail(p);
    }
    const size_t n_rem = p.count(9 + n, "n_remissions");
    if (p.failed()) return fail(p);
    const std::string what =
        " for n=" + std::to_string(n) + ", n_remissions=" + std::to_string(n_rem);
    if (!check_fields(p, n + n_rem + 22, n + n_rem + 24, what)) return fail(p);
    if (!p.failed() && n == 0) p.fail_field("n", "must be >= 1");
    if (!p.failed() && !(angular_res > 0.0)) p.fail_field("angular_res", "must be > 0");
    if (!p.failed() && !(max_range > 0.0 && max_range <= kMaxLaserRangeM)) {
      p.fail_field("max_range", std::string("must be > 0 and <= ") + kMaxRangeText);
    }
    if (p.failed()) return fail(p);

    Laser laser;
    p.ranges(9, n, laser.ranges_m);
    for (size_t i = 0; i < n_rem && !p.failed(); ++i) {
      p.number(10 + n + i, numbered("remission_", i + 1));
    }
    const size_t base = 10 + n + n_rem;
    const Pose2 laser_pose = p.pose(base, "laser_");
    const Pose2 robot_pose = p.pose(base + 3, "robot_");
    const char* const tail_fields[] = {"tv", "rv", "forward_safety_dist", "side_safety_dist",
                                       "turn_axis"};
    for (size_t i = 0; i < 5; ++i) p.number(base + 6 + i, tail_fields[i]);
    const double timestamp = p.finite(base + 11, "ipc_timestamp");
    if (p.failed()) return fail(p);

    laser.mount = robot_pose.inverse() * laser_pose;
    laser.angle_min_rad = start_angle;
    laser.angle_increment_rad = angular_res;
    laser.range_min_m = 0.0;
    laser.range_max_m = max_range;
    // Whatever validate() would refuse later is this line's error, so every scan the
    // reader returns is valid (fuzz_carmen_log found a laser mounted 101 m off).
    Scan single;
    single.lasers.push_back(std::move(laser));
    if (const Status valid = validate(single); !valid.ok()) {
      p.fail("laser pose relative to robot pose: " + valid.error());
      return fail(p);
    }
    laser = std::move(single.lasers.front());

    // Consecutive ROBOTLASER1 lines with the same timestamp are one multi-laser scan.
    if (last_was_robotlaser_ && !log_.scans.empty() && log_.scans.back().timestamp_s == timestamp) {
      log_.scans.back().scan.lasers.push_back(std::move(laser));
      return true;
    }
    if (at_scan_limit()) return false;
    LogScan entry;
    entry.timestamp_s = timestamp;
    entry.odometry = robot_pose;
    entry.scan.lasers.push_back(std::move(laser));
    add_scan(std::move(entry), line_number);
    last_was_robotlaser_ = true;
    return true;
  }

  bool truepos(size_t line_number) {
    last_was_robotlaser_ = false;
    LineParser p(name_, line_number, "TRUEPOS", tokens_);
    // TRUEPOS true_x true_y true_theta odom_x odom_y odom_theta ts host logger_ts
    if (!check_fields(p, 8, 10, "")) return fail(p);
    const Pose2 pose = p.pose(1, "true_");
    p.pose(4, "odom_");
    const double timestamp = p.finite(7, "ipc_timestamp");
    if (p.failed()) return fail(p);
    true_poses_.push_back({timestamp, pose});
    return true;
  }

  void add_scan(LogScan entry, size_t line_number) {
    entry.index = log_.scans.size();
    entry.line = line_number;
    entry.scan.timestamp_s = entry.timestamp_s;
    log_.scans.push_back(std::move(entry));
  }

  // Each scan takes the TRUEPOS whose timestamp is nearest its own, if within 1 ms.
  void attach_true_poses() {
    if (true_poses_.empty()) return;
    std::stable_sort(
        true_poses_.begin(), true_poses_.end(),
        [](const TruePos& a, const TruePos& b) { return a.timestamp_s < b.timestamp_s; });
    for (LogScan& scan : log_.scans) {
      const auto it =
          std::lower_bound(true_poses_.begin(), true_poses_.end(), scan.timestamp_s,
                           [](const TruePos& t, double ts) { return t.timestamp_s < ts; });
      const TruePos* best = nullptr;
      double best_dt = kTruePosToleranceSeconds;
      for (auto c = it == true_poses_.begin() ? it : std::prev(it);
           c != true_poses_.end() && c <= it; ++c) {
        const double dt = std::abs(c->timestamp_s - scan.timestamp_s);
        if (dt <= best_dt) {
          best = &*c;
          best_dt = dt;
        }
      }
      if (best != nullptr) scan.true_pose = best->pose;
    }
  }

  const std::string& name_;
  const CarmenReadOptions& options_;
  CarmenLog log_;
  std::vector<std::string_view> tokens_;
  std::vector<size_t> flaser_scans_;
  std::vector<TruePos> true_poses_;
  double max_flaser_reading_ = 0.0;
  bool last_was_robotlaser_ = false;
  bool stopped_at_limit_ = false;
  size_t first_other_line_ = 0;     // first line with a record this reader skips
  std::string first_other_record_;  // its first word
  std::string error_;
};

}  // namespace

Result<CarmenLog> parse_carmen_log(std::string_view text, const std::string& name,
                                   const CarmenReadOptions& options) {
  if (options.flaser_range_max_m < 0.0 || !std::isfinite(options.flaser_range_max_m)) {
    return make_error("flaser_range_max_m must be >= 0 (0 = largest reading in the log)");
  }
  if (options.flaser_range_min_m < 0.0 || !std::isfinite(options.flaser_range_min_m) ||
      (options.flaser_range_max_m > 0.0 &&
       options.flaser_range_min_m >= options.flaser_range_max_m)) {
    return make_error("flaser_range_min_m must be >= 0 and < flaser_range_max_m");
  }
  Parser parser(name, options);
  size_t line_number = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t end = text.find('\n', pos);
    if (end == std::string_view::npos) end = text.size();
    ++line_number;
    if (!parser.line(text.substr(pos, end - pos), line_number)) break;
    pos = end + 1;
  }
  if (!parser.error().empty()) return make_error(parser.error());
  CarmenLog log = parser.finish();
  if (log.scans.empty()) return make_error(parser.no_scans_error(line_number));
  return log;
}

Result<CarmenLog> read_carmen_log(const std::filesystem::path& path,
                                  const CarmenReadOptions& options) {
  Result<std::string> text = read_whole_file(path);
  if (!text.ok()) return make_error(text.error());
  return parse_carmen_log(*text, path.string(), options);
}

std::vector<Pose2> odometry_deltas(const CarmenLog& log) {
  std::vector<Pose2> deltas;
  deltas.reserve(log.scans.size());
  for (size_t i = 0; i < log.scans.size(); ++i) {
    deltas.push_back(i == 0 ? Pose2()
                            : Pose2::between(log.scans[i - 1].odometry, log.scans[i].odometry));
  }
  return deltas;
}

}  // namespace psoloc
