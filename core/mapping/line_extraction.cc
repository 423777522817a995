#include "core/mapping/line_extraction.h"

#include "core/common/field_rule.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_set>

#include "core/common/random.h"
#include "core/geometry/angle.h"

namespace psoloc {
namespace {

Status require(bool ok, const char* field, double value, const char* rule) {
  return require_rule(ok, std::string("walls.") + field, value, rule);
}

struct Line {
  Eigen::Vector2d point;      // on the line
  Eigen::Vector2d direction;  // unit
  double distance(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - point;
    return std::abs(direction.x() * d.y() - direction.y() * d.x());
  }
  double along(const Eigen::Vector2d& p) const { return direction.dot(p - point); }
  Eigen::Vector2d at(double t) const { return point + t * direction; }
};

// Total least squares: the principal axis through the centroid.
Line fit_line(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& p : points) cov += (p - mean) * (p - mean).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(cov);
  return {mean, solver.eigenvectors().col(1).normalized()};
}

Line line_of(const Segment& s) { return {s.a, (s.b - s.a).normalized()}; }

// Angle between two undirected lines, in [0, pi/2].
double line_angle(const Segment& a, const Segment& b) {
  const double cosine = std::abs((a.b - a.a).normalized().dot((b.b - b.a).normalized()));
  return std::acos(std::min(1.0, cosine));
}

bool intersect(const Segment& s, const Segment& t, Eigen::Vector2d* out) {
  const Eigen::Vector2d r = s.b - s.a;
  const Eigen::Vector2d q = t.b - t.a;
  const double denom = r.x() * q.y() - r.y() * q.x();
  if (std::abs(denom) < 1e-12) return false;
  const Eigen::Vector2d w = t.a - s.a;
  const double u = (w.x() * q.y() - w.y() * q.x()) / denom;
  *out = s.a + u * r;
  return true;
}

// Refits one wall (the inliers of `line` between `from` and `to` along it) on its
// own points, twice with half the inlier band: points of a perpendicular wall
// near a corner lie inside the full band and would tilt a short wall.
Segment refine_segment(const std::vector<Eigen::Vector2d>& on_line, const Line& line, double from,
                       double to, const LineExtractionConfig& config) {
  std::vector<Eigen::Vector2d> run;
  for (const auto& p : on_line) {
    const double t = line.along(p);
    if (t >= from && t <= to) run.push_back(p);
  }
  Line fitted = line;
  for (int round = 0; round < 2; ++round) {
    std::vector<Eigen::Vector2d> core;
    for (const auto& p : run) {
      if (fitted.distance(p) < 0.5 * config.inlier_distance_m) core.push_back(p);
    }
    if (core.size() < 2) break;
    fitted = fit_line(core);
  }
  double lo = 1e300, hi = -1e300;
  for (const auto& p : run) {
    lo = std::min(lo, fitted.along(p));
    hi = std::max(hi, fitted.along(p));
  }
  return {fitted.at(lo), fitted.at(hi)};
}

}  // namespace

Status validate(const LineExtractionConfig& c) {
  const auto pos = [](double v) { return std::isfinite(v) && v > 0.0; };
  for (const Status& s : {
           require(pos(c.voxel_m), "voxel_m", c.voxel_m, "> 0"),
           require(pos(c.inlier_distance_m), "inlier_distance_m", c.inlier_distance_m, "> 0"),
           require(c.ransac_iterations >= 1, "ransac_iterations", c.ransac_iterations, ">= 1"),
           require(c.min_inliers >= 2, "min_inliers", c.min_inliers, ">= 2"),
           require(pos(c.max_gap_m), "max_gap_m", c.max_gap_m, "> 0"),
           require(std::isfinite(c.min_segment_length_m) && c.min_segment_length_m >= 0.0,
                   "min_segment_length_m", c.min_segment_length_m, ">= 0"),
           require(c.max_lines >= 1, "max_lines", c.max_lines, ">= 1"),
           require(pos(c.merge_angle_rad), "merge_angle_deg", c.merge_angle_rad, "> 0"),
           require(pos(c.merge_distance_m), "merge_distance_m", c.merge_distance_m, "> 0"),
           require(pos(c.corner_distance_m), "corner_distance_m", c.corner_distance_m, "> 0"),
           require(c.corner_min_angle_rad > 0.0 && c.corner_min_angle_rad < kPi / 2,
                   "corner_min_angle_deg", c.corner_min_angle_rad, "in (0, 90 deg)"),
       }) {
    if (!s.ok()) return s;
  }
  return Status::Ok();
}

std::vector<Eigen::Vector2d> accumulate_scan_points(const std::vector<PosedScan>& scans) {
  std::vector<Eigen::Vector2d> points;
  for (const PosedScan& posed : scans) {
    for (const Laser& laser : posed.scan.lasers) {
      const Pose2 laser_pose = posed.pose * laser.mount;
      for (size_t i = 0; i < laser.ranges_m.size(); ++i) {
        if (!laser.is_return(i)) continue;
        const double r = laser.ranges_m[i];
        const double a = laser.beam_angle(i);
        points.push_back(laser_pose * Eigen::Vector2d(r * std::cos(a), r * std::sin(a)));
      }
    }
  }
  return points;
}

std::vector<Eigen::Vector2d> voxel_downsample(const std::vector<Eigen::Vector2d>& points,
                                              double voxel_m) {
  std::unordered_set<uint64_t> seen;
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& p : points) {
    const auto ix = static_cast<int64_t>(std::floor(p.x() / voxel_m));
    const auto iy = static_cast<int64_t>(std::floor(p.y() / voxel_m));
    const uint64_t key =
        (static_cast<uint64_t>(ix) << 32) ^ (static_cast<uint64_t>(iy) & 0xffffffffULL);
    if (seen.insert(key).second) out.push_back(p);
  }
  return out;
}

std::vector<Segment> extract_segments(const std::vector<Eigen::Vector2d>& points,
                                      const LineExtractionConfig& config) {
  std::vector<Segment> segments;
  std::vector<Eigen::Vector2d> remaining = points;
  Rng rng(config.seed);
  const auto min_inliers = static_cast<size_t>(config.min_inliers);
  for (int line = 0; line < config.max_lines && remaining.size() >= min_inliers; ++line) {
    size_t best_count = 0;
    Line best{Eigen::Vector2d::Zero(), Eigen::Vector2d::UnitX()};
    for (int it = 0; it < config.ransac_iterations; ++it) {
      const size_t i = rng.uniform_index(remaining.size());
      const size_t j = rng.uniform_index(remaining.size());
      const Eigen::Vector2d d = remaining[j] - remaining[i];
      if (d.norm() < 1e-6) continue;
      const Line candidate{remaining[i], d.normalized()};
      size_t count = 0;
      for (const auto& p : remaining) count += candidate.distance(p) < config.inlier_distance_m;
      if (count > best_count) {
        best_count = count;
        best = candidate;
      }
    }
    if (best_count < min_inliers) break;
    // Refit on the inliers, then take the refit line's inliers (one more round).
    std::vector<Eigen::Vector2d> inliers;
    for (const auto& p : remaining) {
      if (best.distance(p) < config.inlier_distance_m) inliers.push_back(p);
    }
    const Line fitted = fit_line(inliers);
    std::vector<Eigen::Vector2d> rest;
    std::vector<Eigen::Vector2d> on_line;
    std::vector<double> along;
    for (const auto& p : remaining) {
      if (fitted.distance(p) < config.inlier_distance_m) {
        along.push_back(fitted.along(p));
        on_line.push_back(p);
      } else {
        rest.push_back(p);
      }
    }
    if (along.size() < min_inliers) break;  // the refit lost its support: nothing stable left
    remaining = std::move(rest);
    // Split at gaps: one infinite line may carry several walls.
    std::sort(along.begin(), along.end());
    size_t start = 0;
    for (size_t k = 1; k <= along.size(); ++k) {
      if (k < along.size() && along[k] - along[k - 1] <= config.max_gap_m) continue;
      const double length = along[k - 1] - along[start];
      if (k - start >= 2 && length >= config.min_segment_length_m) {
        segments.push_back(refine_segment(on_line, fitted, along[start], along[k - 1], config));
      }
      start = k;
    }
  }
  return segments;
}

std::vector<Segment> merge_collinear_segments(std::vector<Segment> segments,
                                              const LineExtractionConfig& config) {
  bool merged = true;
  while (merged) {
    merged = false;
    for (size_t i = 0; i < segments.size() && !merged; ++i) {
      for (size_t j = i + 1; j < segments.size() && !merged; ++j) {
        const Segment& s = segments[i];
        const Segment& t = segments[j];
        if (line_angle(s, t) > config.merge_angle_rad) continue;
        const Line ls = line_of(s.length() >= t.length() ? s : t);
        if (ls.distance(s.a) > config.merge_distance_m ||
            ls.distance(s.b) > config.merge_distance_m ||
            ls.distance(t.a) > config.merge_distance_m ||
            ls.distance(t.b) > config.merge_distance_m) {
          continue;
        }
        const double s0 = std::min(ls.along(s.a), ls.along(s.b));
        const double s1 = std::max(ls.along(s.a), ls.along(s.b));
        const double t0 = std::min(ls.along(t.a), ls.along(t.b));
        const double t1 = std::max(ls.along(t.a), ls.along(t.b));
        const double gap = std::max(t0 - s1, s0 - t1);
        if (gap > config.max_gap_m) continue;
        // Length-weighted line through both, spanning both.
        const double ws = s.length(), wt = t.length();
        Eigen::Vector2d ds = (s.b - s.a).normalized(), dt = (t.b - t.a).normalized();
        if (ds.dot(dt) < 0.0) dt = -dt;
        const Line joined{(ws * (s.a + s.b) / 2 + wt * (t.a + t.b) / 2) / (ws + wt),
                          (ws * ds + wt * dt).normalized()};
        double lo = 1e300, hi = -1e300;
        for (const auto& p : {s.a, s.b, t.a, t.b}) {
          lo = std::min(lo, joined.along(p));
          hi = std::max(hi, joined.along(p));
        }
        segments[i] = {joined.at(lo), joined.at(hi)};
        segments.erase(segments.begin() + static_cast<std::ptrdiff_t>(j));
        merged = true;
      }
    }
  }
  return segments;
}

WallMap build_wall_map(const std::vector<Segment>& input, const LineExtractionConfig& config) {
  std::vector<Segment> segments = input;
  const size_t n = segments.size();
  // End e = 2 * segment + k (k = 0: a, 1: b).
  auto end_point = [&](size_t e) -> Eigen::Vector2d& {
    return e % 2 == 0 ? segments[e / 2].a : segments[e / 2].b;
  };
  struct Candidate {
    double cost;
    size_t e1, e2;
    Eigen::Vector2d corner;
  };
  std::vector<Candidate> candidates;
  for (size_t i = 0; i < n; ++i) {
    for (size_t j = i + 1; j < n; ++j) {
      if (line_angle(segments[i], segments[j]) < config.corner_min_angle_rad) continue;
      Eigen::Vector2d x;
      if (!intersect(segments[i], segments[j], &x)) continue;
      for (size_t ki = 0; ki < 2; ++ki) {
        for (size_t kj = 0; kj < 2; ++kj) {
          const size_t e1 = 2 * i + ki, e2 = 2 * j + kj;
          const double cost = std::max((x - end_point(e1)).norm(), (x - end_point(e2)).norm());
          if (cost <= config.corner_distance_m) candidates.push_back({cost, e1, e2, x});
        }
      }
    }
  }
  std::stable_sort(candidates.begin(), candidates.end(),
                   [](const Candidate& a, const Candidate& b) { return a.cost < b.cost; });
  std::vector<long> partner(2 * n, -1);
  for (const Candidate& c : candidates) {
    // One corner per end, and a segment's two ends never join the same neighbour.
    if (partner[c.e1] >= 0 || partner[c.e2] >= 0) continue;
    const size_t other1 = c.e1 ^ 1U;
    if (partner[other1] >= 0 && static_cast<size_t>(partner[other1]) / 2 == c.e2 / 2) continue;
    partner[c.e1] = static_cast<long>(c.e2);
    partner[c.e2] = static_cast<long>(c.e1);
    end_point(c.e1) = c.corner;
    end_point(c.e2) = c.corner;
  }
  WallMap map;
  std::vector<bool> used(n, false);
  for (size_t s = 0; s < n; ++s) {
    if (used[s]) continue;
    Polygon corners;
    std::vector<size_t> chain{s};
    size_t out_end = 2 * s + 1;
    bool closed = false;
    while (partner[out_end] >= 0) {
      corners.push_back(end_point(out_end));
      const auto next = static_cast<size_t>(partner[out_end]);
      if (next / 2 == s) {
        closed = next == 2 * s;
        break;
      }
      if (std::find(chain.begin(), chain.end(), next / 2) != chain.end() || used[next / 2]) break;
      chain.push_back(next / 2);
      out_end = next ^ 1U;
    }
    if (closed && corners.size() >= 3) {
      for (size_t c : chain) used[c] = true;
      map.polygons.push_back(std::move(corners));
    }
  }
  for (size_t s = 0; s < n; ++s) {
    if (!used[s] && segments[s].length() > 1e-9) map.segments.push_back(segments[s]);
  }
  return map;
}

Result<WallMap> extract_wall_map(const std::vector<PosedScan>& scans,
                                 const LineExtractionConfig& config) {
  if (Status s = validate(config); !s.ok()) return make_error(s.error());
  const std::vector<Eigen::Vector2d> points =
      voxel_downsample(accumulate_scan_points(scans), config.voxel_m);
  std::vector<Segment> segments =
      merge_collinear_segments(extract_segments(points, config), config);
  WallMap map = build_wall_map(segments, config);
  if (map.polygons.empty() && map.segments.empty()) {
    return make_error("walls: no wall found in " + std::to_string(points.size()) + " points");
  }
  if (Status s = validate(map); !s.ok()) return make_error("walls: " + s.error());
  return map;
}

}  // namespace psoloc
