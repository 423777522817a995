#include "core/distance/euclidean_distance_transform.h"

#include <cassert>
#include <cmath>
#include <limits>

namespace psoloc {

void lower_envelope_1d(std::span<const double> site_pos, std::span<const double> site_cost,
                       std::span<const double> query_pos, std::span<double> out) {
  assert(site_pos.size() == site_cost.size() && query_pos.size() == out.size());
  const double inf = std::numeric_limits<double>::infinity();
  // v: sites on the envelope; z[k], z[k+1]: where parabola v[k] is lowest.
  thread_local std::vector<size_t> v;
  thread_local std::vector<double> z;
  v.resize(site_pos.size());
  z.resize(site_pos.size() + 1);
  int k = -1;
  for (size_t q = 0; q < site_pos.size(); ++q) {
    if (!std::isfinite(site_cost[q])) continue;
    const double fq = site_cost[q] + site_pos[q] * site_pos[q];
    double s = -inf;
    while (k >= 0) {
      const size_t p = v[static_cast<size_t>(k)];
      // Intersection of the parabolas rooted at sites p and q.
      s = (fq - (site_cost[p] + site_pos[p] * site_pos[p])) / (2.0 * (site_pos[q] - site_pos[p]));
      if (s > z[static_cast<size_t>(k)]) break;
      --k;
    }
    if (k < 0) s = -inf;
    ++k;
    v[static_cast<size_t>(k)] = q;
    z[static_cast<size_t>(k)] = s;
    z[static_cast<size_t>(k) + 1] = inf;
  }
  if (k < 0) {
    for (double& o : out) o = inf;
    return;
  }
  size_t e = 0;
  for (size_t i = 0; i < query_pos.size(); ++i) {
    const double x = query_pos[i];
    while (z[e + 1] < x) ++e;
    const double dx = x - site_pos[v[e]];
    out[i] = dx * dx + site_cost[v[e]];
  }
}

namespace {

std::vector<double> positions(const Lattice1d& lattice) {
  std::vector<double> out(static_cast<size_t>(lattice.count));
  for (int k = 0; k < lattice.count; ++k)
    out[static_cast<size_t>(k)] = lattice.origin + k * lattice.step;
  return out;
}

}  // namespace

void euclidean_distance_transform(const std::vector<uint8_t>& occupied, const Lattice1d& site_x,
                                  const Lattice1d& site_y, const Lattice1d& query_x,
                                  const Lattice1d& query_y, std::span<float> out) {
  const size_t snx = static_cast<size_t>(site_x.count);
  const size_t sny = static_cast<size_t>(site_y.count);
  const size_t qnx = static_cast<size_t>(query_x.count);
  const size_t qny = static_cast<size_t>(query_y.count);
  assert(occupied.size() == snx * sny && out.size() == qnx * qny);
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<double> sx = positions(site_x);
  const std::vector<double> sy = positions(site_y);
  const std::vector<double> qx = positions(query_x);
  const std::vector<double> qy = positions(query_y);

  // Pass 1, along y: g[j][i] = squared distance from query row j to the nearest
  // occupied site of site column i.
  std::vector<double> g(qny * snx);
  std::vector<double> column_cost(sny);
  std::vector<double> column_out(qny);
  for (size_t i = 0; i < snx; ++i) {
    for (size_t j = 0; j < sny; ++j) column_cost[j] = occupied[j * snx + i] != 0 ? 0.0 : inf;
    lower_envelope_1d(sy, column_cost, qy, column_out);
    for (size_t j = 0; j < qny; ++j) g[j * snx + i] = column_out[j];
  }
  // Pass 2, along x: envelope of the parabolas (x - sx[i])^2 + g[j][i].
  std::vector<double> row_out(qnx);
  for (size_t j = 0; j < qny; ++j) {
    lower_envelope_1d(sx, std::span<const double>(g).subspan(j * snx, snx), qx, row_out);
    for (size_t i = 0; i < qnx; ++i) out[j * qnx + i] = static_cast<float>(std::sqrt(row_out[i]));
  }
}

std::vector<float> euclidean_distance_transform(const std::vector<uint8_t>& occupied, int width,
                                                int height) {
  std::vector<float> out(static_cast<size_t>(width) * static_cast<size_t>(height));
  const Lattice1d x{0.0, 1.0, width};
  const Lattice1d y{0.0, 1.0, height};
  euclidean_distance_transform(occupied, x, y, x, y, out);
  return out;
}

}  // namespace psoloc
