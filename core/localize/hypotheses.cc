#include "core/localize/hypotheses.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace psoloc {

namespace {

Pose2 to_pose(const Eigen::VectorXd& v) { return {v(0), v(1), normalize_angle(v(2))}; }

bool same_basin(const Pose2& a, const Pose2& b, double separation_m, double separation_rad) {
  return std::hypot(a.x - b.x, a.y - b.y) < separation_m &&
         std::abs(angle_diff(a.theta, b.theta)) < separation_rad;
}

bool is_distinct(const Pose2& pose, const std::vector<Hypothesis>& picked, double separation_m,
                 double separation_rad) {
  for (const Hypothesis& h : picked) {
    if (same_basin(pose, h.pose, separation_m, separation_rad)) return false;
  }
  return true;
}

}  // namespace

std::vector<Hypothesis> distinct_minima(const OptimizationResult& run, int count,
                                        double separation_m, double separation_rad,
                                        double fitness_margin_m) {
  std::vector<Hypothesis> picked;
  picked.push_back({to_pose(run.best), run.best_fitness});
  if (count <= 1 || run.memory.cols() == 0) return picked;

  std::vector<Eigen::Index> order(static_cast<size_t>(run.memory.cols()));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return run.memory_fitness(a) < run.memory_fitness(b);
  });
  for (Eigen::Index k : order) {
    if (static_cast<int>(picked.size()) >= count) break;
    if (run.memory_fitness(k) > run.best_fitness + fitness_margin_m) break;  // sorted
    const Pose2 pose = to_pose(run.memory.col(k));
    if (is_distinct(pose, picked, separation_m, separation_rad)) {
      picked.push_back({pose, run.memory_fitness(k)});
    }
  }
  return picked;
}

void merge_hypotheses(std::vector<Hypothesis>* pool, const std::vector<Hypothesis>& found,
                      int capacity, double separation_m, double separation_rad) {
  std::vector<Hypothesis> all = *pool;
  all.insert(all.end(), found.begin(), found.end());
  std::stable_sort(all.begin(), all.end(),
                   [](const Hypothesis& a, const Hypothesis& b) { return a.fitness < b.fitness; });
  pool->clear();
  for (const Hypothesis& h : all) {
    if (static_cast<int>(pool->size()) >= capacity) break;
    if (is_distinct(h.pose, *pool, separation_m, separation_rad)) pool->push_back(h);
  }
}

}  // namespace psoloc
