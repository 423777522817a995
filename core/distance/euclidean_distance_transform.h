#pragma once

// Exact Euclidean distance transforms by the lower envelope of parabolas
// (Felzenszwalb & Huttenlocher, "Distance Transforms of Sampled Functions", 2012).
// Generalised so the sites (occupied cells) and the query nodes (the distance
// field) may lie on different lattices: both passes stay exact and O(sites + queries)
// per line.

#include <cstdint>
#include <span>
#include <vector>

namespace psoloc {

// out[q] = min_s (query_pos[q] - site_pos[s])^2 + site_cost[s]. site_pos strictly
// ascending, query_pos ascending; infinite costs are no site. All-infinite: +inf.
// O(sites + queries).
void lower_envelope_1d(std::span<const double> site_pos, std::span<const double> site_cost,
                       std::span<const double> query_pos, std::span<double> out);

// A regular 1D lattice: node k at origin + k * step.
struct Lattice1d {
  double origin = 0.0;  // m
  double step = 1.0;    // m, > 0
  int count = 0;
};

// Distance from every query node (i, j) of query_x x query_y to the nearest
// occupied site of the site lattice site_x x site_y. occupied is row-major
// (site_y rows of site_x.count), out is row-major (query_y.count rows of
// query_x.count), size query_x.count * query_y.count. No occupied site: +inf.
// O(site_x.count * (site_y.count + query_y.count) + query_y.count * (site_x.count +
// query_x.count)).
void euclidean_distance_transform(const std::vector<uint8_t>& occupied, const Lattice1d& site_x,
                                  const Lattice1d& site_y, const Lattice1d& query_x,
                                  const Lattice1d& query_y, std::span<float> out);

// The classic same-lattice EDT: distance in cells from each cell to the nearest
// nonzero cell of a width x height row-major image.
std::vector<float> euclidean_distance_transform(const std::vector<uint8_t>& occupied, int width,
                                                int height);

}  // namespace psoloc
