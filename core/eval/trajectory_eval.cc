#include "core/eval/trajectory_eval.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace psoloc {
namespace {

Result<std::string> slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error(path.string() + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Splits the non-comment lines into numbers; `fields` is the minimum count.
template <typename F>
Status for_each_record(const std::string& text, const std::string& name, size_t fields,
                       const char* layout, F&& on_record) {
  std::istringstream lines(text);
  std::string line;
  size_t number = 0;
  while (std::getline(lines, line)) {
    ++number;
    const size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') continue;
    std::istringstream words(line);
    std::vector<double> values;
    std::string word;
    while (words >> word) {
      char* end = nullptr;
      const double v = std::strtod(word.c_str(), &end);
      if (end == word.c_str() || *end != '\0' || !std::isfinite(v)) {
        return make_error(name + ":" + std::to_string(number) + ": '" + word +
                          "' is not a finite number");
      }
      values.push_back(v);
    }
    if (values.size() < fields) {
      return make_error(name + ":" + std::to_string(number) + ": expected " + layout + ", got " +
                        std::to_string(values.size()) + " fields");
    }
    on_record(values);
  }
  return Status::Ok();
}

void sort_by_time(Trajectory& trajectory) {
  std::stable_sort(
      trajectory.begin(), trajectory.end(),
      [](const StampedPose& a, const StampedPose& b) { return a.timestamp_s < b.timestamp_s; });
}

}  // namespace

Result<Trajectory> parse_tum_trajectory(const std::string& text, const std::string& name) {
  Trajectory trajectory;
  Status s = for_each_record(text, name, 8, "t x y z qx qy qz qw", [&](const auto& v) {
    const double qx = v[4], qy = v[5], qz = v[6], qw = v[7];
    const double yaw = std::atan2(2.0 * (qw * qz + qx * qy), 1.0 - 2.0 * (qy * qy + qz * qz));
    trajectory.push_back({v[0], Pose2(v[1], v[2], normalize_angle(yaw))});
  });
  if (!s.ok()) return make_error(s.error());
  sort_by_time(trajectory);
  return trajectory;
}

Result<Trajectory> read_tum_trajectory(const std::filesystem::path& path) {
  Result<std::string> text = slurp(path);
  if (!text.ok()) return make_error(text.error());
  return parse_tum_trajectory(*text, path.filename().string());
}

std::string format_tum_trajectory(const Trajectory& trajectory) {
  std::string text;
  char line[160];
  for (const StampedPose& p : trajectory) {
    const double half = p.pose.theta / 2.0;
    std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", p.timestamp_s, p.pose.x,
                  p.pose.y, std::sin(half), std::cos(half));
    text += line;
  }
  return text;
}

Status write_tum_trajectory(const Trajectory& trajectory, const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary);
  if (!out) return make_error(path.string() + ": cannot write");
  out << format_tum_trajectory(trajectory);
  out.close();
  if (!out) return make_error(path.string() + ": write failed");
  return Status::Ok();
}

Result<Trajectory> parse_reference_poses(const std::string& text, const std::string& name) {
  Trajectory trajectory;
  Status s = for_each_record(
      text, name, 5, "scan_index ipc_timestamp ref_x ref_y ref_theta ...", [&](const auto& v) {
        trajectory.push_back({v[1], Pose2(v[2], v[3], normalize_angle(v[4]))});
      });
  if (!s.ok()) return make_error(s.error());
  sort_by_time(trajectory);
  return trajectory;
}

Result<Trajectory> read_reference_poses(const std::filesystem::path& path) {
  Result<std::string> text = slurp(path);
  if (!text.ok()) return make_error(text.error());
  return parse_reference_poses(*text, path.filename().string());
}

Result<std::vector<Relation>> parse_relations(const std::string& text, const std::string& name) {
  std::vector<Relation> relations;
  Status s = for_each_record(text, name, 8, "t1 t2 x y z roll pitch yaw", [&](const auto& v) {
    relations.push_back({v[0], v[1], Pose2(v[2], v[3], normalize_angle(v[7]))});
  });
  if (!s.ok()) return make_error(s.error());
  return relations;
}

Result<std::vector<Relation>> read_relations(const std::filesystem::path& path) {
  Result<std::string> text = slurp(path);
  if (!text.ok()) return make_error(text.error());
  return parse_relations(*text, path.filename().string());
}

std::optional<Pose2> find_pose(const Trajectory& trajectory, double t_s, double tolerance_s) {
  const auto it =
      std::lower_bound(trajectory.begin(), trajectory.end(), t_s,
                       [](const StampedPose& p, double t) { return p.timestamp_s < t; });
  const StampedPose* best = nullptr;
  if (it != trajectory.end()) best = &*it;
  if (it != trajectory.begin()) {
    const StampedPose& before = *(it - 1);
    if (best == nullptr || t_s - before.timestamp_s < best->timestamp_s - t_s) best = &before;
  }
  if (best == nullptr || std::abs(best->timestamp_s - t_s) > tolerance_s) return std::nullopt;
  return best->pose;
}

ErrorStats error_stats(const std::vector<double>& values) {
  ErrorStats stats;
  stats.count = values.size();
  if (values.empty()) return stats;
  double sum = 0.0, sum_sq = 0.0;
  for (double v : values) {
    sum += v;
    sum_sq += v * v;
    stats.max = std::max(stats.max, v);
  }
  const double n = static_cast<double>(values.size());
  stats.mean = sum / n;
  double var = 0.0;
  for (double v : values) var += (v - stats.mean) * (v - stats.mean);
  stats.stddev = std::sqrt(var / n);
  stats.rmse = std::sqrt(sum_sq / n);
  return stats;
}

Result<Pose2> fit_se2(const std::vector<Eigen::Vector2d>& from,
                      const std::vector<Eigen::Vector2d>& to) {
  if (from.size() != to.size() || from.size() < 2) {
    return make_error("alignment: needs at least 2 matched poses");
  }
  Eigen::Vector2d mean_from = Eigen::Vector2d::Zero(), mean_to = Eigen::Vector2d::Zero();
  for (size_t i = 0; i < from.size(); ++i) {
    mean_from += from[i];
    mean_to += to[i];
  }
  mean_from /= static_cast<double>(from.size());
  mean_to /= static_cast<double>(from.size());
  // In 2D the optimal rotation has a closed form: atan2 of the summed cross and dot
  // products of the centred points (Umeyama's SVD reduces to this without scale).
  double dot = 0.0, cross = 0.0;
  for (size_t i = 0; i < from.size(); ++i) {
    const Eigen::Vector2d a = from[i] - mean_from;
    const Eigen::Vector2d b = to[i] - mean_to;
    dot += a.dot(b);
    cross += a.x() * b.y() - a.y() * b.x();
  }
  if (std::abs(dot) + std::abs(cross) < 1e-12) {
    return make_error("alignment: the matched positions are all the same point");
  }
  const double theta = std::atan2(cross, dot);
  const Eigen::Rotation2Dd rotation(theta);
  const Eigen::Vector2d t = mean_to - rotation * mean_from;
  return Pose2(t.x(), t.y(), normalize_angle(theta));
}

Result<AbsoluteErrors> absolute_errors(const Trajectory& estimate, const Trajectory& reference,
                                       bool align, double tolerance_s) {
  AbsoluteErrors out;
  out.estimated = estimate.size();
  out.reference = reference.size();
  std::vector<Pose2> est, ref;
  for (const StampedPose& p : estimate) {
    if (std::optional<Pose2> r = find_pose(reference, p.timestamp_s, tolerance_s)) {
      est.push_back(p.pose);
      ref.push_back(*r);
    }
  }
  out.matched = est.size();
  if (est.empty()) return make_error("no estimated pose has a reference pose at the same time");
  if (align) {
    std::vector<Eigen::Vector2d> from, to;
    for (size_t i = 0; i < est.size(); ++i) {
      from.push_back(est[i].translation());
      to.push_back(ref[i].translation());
    }
    Result<Pose2> fit = fit_se2(from, to);
    if (!fit.ok()) return make_error(fit.error());
    out.alignment = *fit;
  }
  std::vector<double> dt, dr;
  for (size_t i = 0; i < est.size(); ++i) {
    const Pose2 aligned = out.alignment * est[i];
    dt.push_back(std::hypot(aligned.x - ref[i].x, aligned.y - ref[i].y));
    dr.push_back(std::abs(angle_diff(aligned.theta, ref[i].theta)));
  }
  out.translation_m = error_stats(dt);
  out.rotation_rad = error_stats(dr);
  return out;
}

RelationErrors relation_errors(const Trajectory& estimate, const std::vector<Relation>& relations,
                               double tolerance_s) {
  RelationErrors out;
  out.relations = relations.size();
  std::vector<double> dt, dr;
  for (const Relation& relation : relations) {
    if (!estimate.empty() &&
        std::min(relation.t1_s, relation.t2_s) >= estimate.front().timestamp_s - tolerance_s &&
        std::max(relation.t1_s, relation.t2_s) <= estimate.back().timestamp_s + tolerance_s) {
      ++out.within_span;
    }
    const std::optional<Pose2> a = find_pose(estimate, relation.t1_s, tolerance_s);
    const std::optional<Pose2> b = find_pose(estimate, relation.t2_s, tolerance_s);
    if (!a || !b) continue;
    const Pose2 motion = Pose2::between(*a, *b);
    dt.push_back(std::hypot(motion.x - relation.motion.x, motion.y - relation.motion.y));
    dr.push_back(std::abs(angle_diff(motion.theta, relation.motion.theta)));
  }
  out.evaluated = dt.size();
  out.coverage = relations.empty() ? 0.0 : static_cast<double>(dt.size()) / relations.size();
  out.span_coverage = out.within_span == 0 ? 0.0 : static_cast<double>(dt.size()) / out.within_span;
  out.translation_m = error_stats(dt);
  out.rotation_rad = error_stats(dr);
  return out;
}

ScanCoverage scan_coverage(const Trajectory& estimate, const std::vector<double>& scan_times_s,
                           double tolerance_s) {
  ScanCoverage out;
  out.scans = scan_times_s.size();
  for (double t : scan_times_s) {
    if (find_pose(estimate, t, tolerance_s)) ++out.with_pose;
  }
  out.coverage = out.scans == 0 ? 0.0 : static_cast<double>(out.with_pose) / out.scans;
  return out;
}

}  // namespace psoloc
