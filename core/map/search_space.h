#pragma once

// SearchSpace: where a robot can be. For a wall map with a free_space raster (a map
// built from data), that raster's free cells, exactly as for a grid. For a wall map
// without one (drawn by hand), inside its outer closed polygon (the one of largest
// area) and outside every other polygon (pillars); with no polygon either, the
// walls' bounding box. For a grid,
// its free cells (a grid with none: contains() is always false and sample() returns
// the grid's centre). Particles are seeded only here, never outside the building.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "core/common/random.h"
#include "core/map/map.h"

namespace psoloc {

class SearchSpace {
 public:
  virtual ~SearchSpace() = default;
  // True when a robot centred at p would be in free space.
  virtual bool contains(const Eigen::Vector2d& p) const = 0;
  // A point drawn uniformly from the free space.
  virtual Eigen::Vector2d sample(Rng& rng) const = 0;
  // Axis-aligned bounds of the free space: {min, max}.
  virtual std::pair<Eigen::Vector2d, Eigen::Vector2d> bounds() const = 0;
  // Free area, m^2.
  virtual double area_m2() const = 0;
};

std::unique_ptr<SearchSpace> make_search_space(const Map& map);

}  // namespace psoloc
