#include "core/mapping/occupancy_mapping.h"

#include "core/common/field_rule.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

namespace psoloc {
namespace {

Status require_mapping(bool ok, const char* field, double value, const char* rule) {
  return require_rule(ok, std::string("mapping.") + field, value, rule);
}

double logit(double p) { return std::log(p / (1.0 - p)); }

// Where a beam ends and whether it is a return, after the max-range rule.
struct Beam {
  Eigen::Vector2d origin;
  Eigen::Vector2d end;
  bool hit = false;
  bool usable = false;
};

Beam make_beam(const Laser& laser, size_t i, const Pose2& laser_pose,
               const OccupancyMappingConfig& config) {
  Beam beam;
  beam.origin = laser_pose.translation();
  const float reading = laser.ranges_m[i];
  const double max_range = config.max_range_m > 0.0
                               ? std::min(config.max_range_m, laser.range_max_m)
                               : laser.range_max_m;
  double range = 0.0;
  if (std::isfinite(reading) && reading >= laser.range_min_m && reading < max_range) {
    range = reading;
    beam.hit = true;
  } else if (std::isnan(reading) || reading < laser.range_min_m) {
    return beam;  // no information
  } else {
    // No return (or beyond the usable range): free space, but only up to the cap.
    if (config.no_return_free_m <= 0.0) return beam;
    range = std::min(config.no_return_free_m, max_range);
  }
  const double angle = laser.beam_angle(i);
  beam.end = laser_pose * Eigen::Vector2d(range * std::cos(angle), range * std::sin(angle));
  beam.usable = true;
  return beam;
}

}  // namespace

Status validate(const OccupancyMappingConfig& c) {
  const auto finite = [](double v) { return std::isfinite(v); };
  for (const Status& s : {
           require_mapping(finite(c.resolution_m) && c.resolution_m > 0.0, "resolution_m",
                           c.resolution_m, "> 0"),
           require_mapping(finite(c.log_odds_hit) && c.log_odds_hit > 0.0, "log_odds_hit",
                           c.log_odds_hit, "> 0"),
           require_mapping(finite(c.log_odds_miss) && c.log_odds_miss < 0.0, "log_odds_miss",
                           c.log_odds_miss, "< 0"),
           require_mapping(finite(c.log_odds_min) && c.log_odds_min < 0.0, "log_odds_min",
                           c.log_odds_min, "< 0"),
           require_mapping(finite(c.log_odds_max) && c.log_odds_max > 0.0, "log_odds_max",
                           c.log_odds_max, "> 0"),
           require_mapping(finite(c.max_range_m) && c.max_range_m >= 0.0, "max_range_m",
                           c.max_range_m, ">= 0"),
           require_mapping(finite(c.no_return_free_m) && c.no_return_free_m >= 0.0,
                           "no_return_free_m", c.no_return_free_m, ">= 0"),
           require_mapping(finite(c.margin_m) && c.margin_m >= 0.0, "margin_m", c.margin_m, ">= 0"),
           require_mapping(c.free_probability > 0.0 &&
                               c.free_probability < c.occupied_probability &&
                               c.occupied_probability < 1.0,
                           "free_probability", c.free_probability, "in (0, occupied_probability)"),
           require_mapping(c.max_cells >= 1, "max_cells", c.max_cells, ">= 1"),
       }) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

OccupancyMapper::OccupancyMapper(const OccupancyMappingConfig& config,
                                 const Eigen::Vector2d& origin, int width, int height)
    : config_(config),
      origin_(origin),
      width_(width),
      height_(height),
      log_odds_(static_cast<size_t>(width) * height, 0.0f),
      observed_(static_cast<size_t>(width) * height, 0) {}

Result<OccupancyMapper> OccupancyMapper::create(const OccupancyMappingConfig& config,
                                                const Eigen::Vector2d& min,
                                                const Eigen::Vector2d& max) {
  if (Status s = validate(config); !s.ok()) return make_error(s.error());
  if (!min.allFinite() || !max.allFinite() || (max - min).minCoeff() < 0.0) {
    return make_error("mapping: the area to map is empty or not finite");
  }
  const double cols = std::ceil((max.x() - min.x()) / config.resolution_m) + 1.0;
  const double rows = std::ceil((max.y() - min.y()) / config.resolution_m) + 1.0;
  if (cols * rows > config.max_cells) {
    return make_error("mapping: the area needs " + std::to_string(cols * rows) +
                      " cells, more than mapping.max_cells " + std::to_string(config.max_cells));
  }
  return OccupancyMapper(config, min, static_cast<int>(cols), static_cast<int>(rows));
}

bool OccupancyMapper::cell_of(const Eigen::Vector2d& p, int* col, int* row) const {
  const double c = std::floor((p.x() - origin_.x()) / config_.resolution_m);
  const double r = std::floor((p.y() - origin_.y()) / config_.resolution_m);
  *col = static_cast<int>(std::clamp(c, -1e9, 1e9));
  *row = static_cast<int>(std::clamp(r, -1e9, 1e9));
  return *col >= 0 && *row >= 0 && *col < width_ && *row < height_;
}

void OccupancyMapper::update(int col, int row, double delta) {
  if (col < 0 || row < 0 || col >= width_ || row >= height_) return;
  const size_t i = index(col, row);
  log_odds_[i] = static_cast<float>(
      std::clamp(log_odds_[i] + delta, config_.log_odds_min, config_.log_odds_max));
  observed_[i] = 1;
}

void OccupancyMapper::trace(int c0, int r0, int c1, int r1, bool hit) {
  // Bresenham over all octants.
  const int dc = std::abs(c1 - c0);
  const int dr = -std::abs(r1 - r0);
  const int sc = c0 < c1 ? 1 : -1;
  const int sr = r0 < r1 ? 1 : -1;
  int err = dc + dr;
  int c = c0;
  int r = r0;
  while (c != c1 || r != r1) {
    update(c, r, config_.log_odds_miss);
    const int e2 = 2 * err;
    if (e2 >= dr) {
      err += dr;
      c += sc;
    }
    if (e2 <= dc) {
      err += dc;
      r += sr;
    }
  }
  if (hit) {
    update(c1, r1, config_.log_odds_hit);
  } else {
    update(c1, r1, config_.log_odds_miss);
  }
}

void OccupancyMapper::insert(const Scan& scan, const Pose2& robot_pose) {
  for (const Laser& laser : scan.lasers) {
    const Pose2 laser_pose = robot_pose * laser.mount;
    for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
      const Beam beam = make_beam(laser, i, laser_pose, config_);
      if (!beam.usable) continue;
      int c0 = 0, r0 = 0, c1 = 0, r1 = 0;
      cell_of(beam.origin, &c0, &r0);
      cell_of(beam.end, &c1, &r1);
      trace(c0, r0, c1, r1, beam.hit);
    }
  }
}

OccupancyGrid OccupancyMapper::grid() const {
  OccupancyGrid grid;
  grid.width = width_;
  grid.height = height_;
  grid.resolution_m = config_.resolution_m;
  grid.origin = Pose2(origin_.x(), origin_.y(), 0.0);
  grid.occupied_threshold = 65;
  grid.free_threshold = 20;
  grid.cells.assign(log_odds_.size(), OccupancyGrid::kUnknown);
  const double occupied = logit(config_.occupied_probability);
  const double free = logit(config_.free_probability);
  for (size_t i = 0; i < log_odds_.size(); ++i) {
    if (observed_[i] == 0) continue;
    if (log_odds_[i] > occupied) {
      grid.cells[i] = OccupancyGrid::kOccupied;
    } else if (log_odds_[i] < free) {
      grid.cells[i] = OccupancyGrid::kFree;
    }
  }
  return grid;
}

std::vector<Eigen::Vector2d> beam_endpoints(const Scan& scan, const Pose2& robot_pose,
                                            const OccupancyMappingConfig& config) {
  std::vector<Eigen::Vector2d> points;
  for (const Laser& laser : scan.lasers) {
    const Pose2 laser_pose = robot_pose * laser.mount;
    for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
      const Beam beam = make_beam(laser, i, laser_pose, config);
      if (beam.usable) points.push_back(beam.end);
    }
  }
  return points;
}

Result<OccupancyGrid> build_occupancy_grid(const std::vector<PosedScan>& scans,
                                           const OccupancyMappingConfig& config) {
  if (Status s = validate(config); !s.ok()) return make_error(s.error());
  if (scans.empty()) return make_error("mapping: no scans to map");
  Eigen::Vector2d min = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector2d max = -min;
  for (const PosedScan& posed : scans) {
    if (Status s = validate(posed.scan); !s.ok()) return make_error("mapping: " + s.error());
    min = min.cwiseMin(posed.pose.translation());
    max = max.cwiseMax(posed.pose.translation());
    for (const Eigen::Vector2d& p : beam_endpoints(posed.scan, posed.pose, config)) {
      min = min.cwiseMin(p);
      max = max.cwiseMax(p);
    }
  }
  const Eigen::Vector2d margin = Eigen::Vector2d::Constant(config.margin_m);
  // Snap the origin to the resolution so maps of overlapping logs share cell borders.
  const Eigen::Vector2d lower =
      ((min - margin) / config.resolution_m).array().floor().matrix() * config.resolution_m;
  Result<OccupancyMapper> mapper = OccupancyMapper::create(config, lower, max + margin);
  if (!mapper.ok()) return make_error(mapper.error());
  for (const PosedScan& posed : scans) mapper->insert(posed.scan, posed.pose);
  return mapper->grid();
}

}  // namespace psoloc
