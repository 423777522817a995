#include "wire/map_convert.h"

#include <climits>

#include "wire/field_check.h"
#include "wire/pose_convert.h"

namespace psoloc {

using convert::check_finite;
using convert::check_positive;
using convert::field;
using convert::indexed;

namespace {

v1::Point2 point_to_proto(const Eigen::Vector2d& p) {
  v1::Point2 out;
  out.set_x(p.x());
  out.set_y(p.y());
  return out;
}

Result<Eigen::Vector2d> point_from_proto(const v1::Point2& p, const std::string& path) {
  PSOLOC_RETURN_IF_ERROR(check_finite(p.x(), field(path, "x")));
  PSOLOC_RETURN_IF_ERROR(check_finite(p.y(), field(path, "y")));
  return Eigen::Vector2d(p.x(), p.y());
}

Result<OccupancyGrid> grid_fields_from_proto(const v1::OccupancyGrid& in, const std::string& path);

void grid_to_proto(const OccupancyGrid& grid, v1::OccupancyGrid* g) {
  g->set_width(static_cast<uint32_t>(grid.width));
  g->set_height(static_cast<uint32_t>(grid.height));
  g->set_resolution(grid.resolution_m);
  *g->mutable_origin() = to_proto(grid.origin);
  g->mutable_cells()->assign(reinterpret_cast<const char*>(grid.cells.data()), grid.cells.size());
  g->set_occupied_threshold(static_cast<uint32_t>(grid.occupied_threshold));
  g->set_free_threshold(static_cast<uint32_t>(grid.free_threshold));
}

Result<Map> walls_from_proto(const v1::WallMap& in, const std::string& path) {
  if (in.polygons().empty() && in.segments().empty()) {
    return make_error(path + " has no polygons and no segments");
  }
  WallMap out;
  out.polygons.reserve(static_cast<size_t>(in.polygons_size()));
  for (int i = 0; i < in.polygons_size(); ++i) {
    const std::string poly_path = indexed(field(path, "polygons"), static_cast<size_t>(i));
    const v1::Polygon& poly = in.polygons(i);
    if (poly.corners_size() < 3) {
      return make_error(poly_path + " has " + std::to_string(poly.corners_size()) +
                        " corners, must be >= 3");
    }
    Polygon corners;
    corners.reserve(static_cast<size_t>(poly.corners_size()));
    for (int j = 0; j < poly.corners_size(); ++j) {
      const std::string corner_path = indexed(field(poly_path, "corners"), static_cast<size_t>(j));
      Result<Eigen::Vector2d> p = point_from_proto(poly.corners(j), corner_path);
      if (!p.ok()) return make_error(p.error());
      // A repeated corner is a zero-length wall (the closing edge included).
      if (!corners.empty() && *p == corners.back()) {
        return make_error(corner_path + " repeats the previous corner (a zero-length wall)");
      }
      corners.push_back(*p);
    }
    if (corners.front() == corners.back()) {
      return make_error(poly_path +
                        " repeats its first corner at the end (polygons close "
                        "themselves; drop the last corner)");
    }
    out.polygons.push_back(std::move(corners));
  }
  out.segments.reserve(static_cast<size_t>(in.segments_size()));
  for (int k = 0; k < in.segments_size(); ++k) {
    const std::string seg_path = indexed(field(path, "segments"), static_cast<size_t>(k));
    Result<Eigen::Vector2d> a = point_from_proto(in.segments(k).a(), field(seg_path, "a"));
    if (!a.ok()) return make_error(a.error());
    Result<Eigen::Vector2d> b = point_from_proto(in.segments(k).b(), field(seg_path, "b"));
    if (!b.ok()) return make_error(b.error());
    if (*a == *b) return make_error(seg_path + " has zero length");
    out.segments.push_back(Segment{*a, *b});
  }
  if (in.has_free_space()) {
    Result<OccupancyGrid> free_space =
        grid_fields_from_proto(in.free_space(), field(path, "free_space"));
    if (!free_space.ok()) return make_error(free_space.error());
    out.free_space = std::move(free_space).value();
    if (Status s = validate(out); !s.ok()) return make_error(path + ": " + s.error());
  }
  return Map(std::move(out));
}

Result<int> threshold_from_proto(uint32_t value, int fallback, const std::string& path) {
  if (value == 0) return fallback;
  if (value > 100) {
    return make_error(path + " is " + std::to_string(value) + ", must be <= 100 (percent)");
  }
  return static_cast<int>(value);
}

Result<OccupancyGrid> grid_fields_from_proto(const v1::OccupancyGrid& in, const std::string& path) {
  if (in.width() == 0 || in.width() > INT_MAX) {
    return make_error(field(path, "width") + " is " + std::to_string(in.width()) +
                      ", must be in 1.." + std::to_string(INT_MAX));
  }
  if (in.height() == 0 || in.height() > INT_MAX) {
    return make_error(field(path, "height") + " is " + std::to_string(in.height()) +
                      ", must be in 1.." + std::to_string(INT_MAX));
  }
  PSOLOC_RETURN_IF_ERROR(check_positive(in.resolution(), field(path, "resolution")));
  Result<Pose2> origin = from_proto(in.origin(), field(path, "origin"));
  if (!origin.ok()) return make_error(origin.error());
  const uint64_t expected = uint64_t{in.width()} * uint64_t{in.height()};
  if (in.cells().size() != expected) {
    return make_error(field(path, "cells") + " has " + std::to_string(in.cells().size()) +
                      " bytes, expected width x height = " + std::to_string(expected));
  }
  OccupancyGrid grid;
  Result<int> occupied = threshold_from_proto(in.occupied_threshold(), grid.occupied_threshold,
                                              field(path, "occupied_threshold"));
  if (!occupied.ok()) return make_error(occupied.error());
  Result<int> free_t =
      threshold_from_proto(in.free_threshold(), grid.free_threshold, field(path, "free_threshold"));
  if (!free_t.ok()) return make_error(free_t.error());
  if (*free_t >= *occupied) {
    return make_error(field(path, "free_threshold") + " (" + std::to_string(*free_t) +
                      ") must be < occupied_threshold (" + std::to_string(*occupied) + ")");
  }
  const std::string& bytes = in.cells();
  for (size_t i = 0; i < bytes.size(); ++i) {
    const auto value = static_cast<int8_t>(bytes[i]);
    if (value < -1 || value > 100) {
      return make_error(indexed(field(path, "cells"), i) + " is " + std::to_string(value) +
                        ", must be -1 (unknown) or 0..100");
    }
  }
  grid.width = static_cast<int>(in.width());
  grid.height = static_cast<int>(in.height());
  grid.resolution_m = in.resolution();
  grid.origin = *origin;
  grid.occupied_threshold = *occupied;
  grid.free_threshold = *free_t;
  grid.cells.resize(bytes.size());
  for (size_t i = 0; i < bytes.size(); ++i) grid.cells[i] = static_cast<int8_t>(bytes[i]);
  return grid;
}

Result<Map> grid_from_proto(const v1::OccupancyGrid& in, const std::string& path) {
  Result<OccupancyGrid> grid = grid_fields_from_proto(in, path);
  if (!grid.ok()) return make_error(grid.error());
  return Map(std::move(grid).value());
}

}  // namespace

v1::Map to_proto(const Map& map, const std::string& name) {
  v1::Map out;
  out.set_name(name);
  if (const auto* walls = std::get_if<WallMap>(&map)) {
    v1::WallMap* w = out.mutable_walls();
    for (const Polygon& polygon : walls->polygons) {
      v1::Polygon* p = w->add_polygons();
      for (const Eigen::Vector2d& corner : polygon) *p->add_corners() = point_to_proto(corner);
    }
    for (const Segment& segment : walls->segments) {
      v1::WallSegment* s = w->add_segments();
      *s->mutable_a() = point_to_proto(segment.a);
      *s->mutable_b() = point_to_proto(segment.b);
    }
    if (walls->free_space) grid_to_proto(*walls->free_space, w->mutable_free_space());
  } else {
    grid_to_proto(std::get<OccupancyGrid>(map), out.mutable_grid());
  }
  return out;
}

Result<Map> from_proto(const v1::Map& map) {
  switch (map.kind_case()) {
    case v1::Map::kWalls:
      return walls_from_proto(map.walls(), "map.walls");
    case v1::Map::kGrid:
      return grid_from_proto(map.grid(), "map.grid");
    case v1::Map::KIND_NOT_SET:
      break;
  }
  return make_error("map has neither walls nor grid");
}

MapSize map_size(const v1::Map& map) {
  MapSize size;
  if (map.has_grid()) {
    size.cells = uint64_t{map.grid().width()} * uint64_t{map.grid().height()};
  } else if (map.has_walls()) {
    for (const v1::Polygon& polygon : map.walls().polygons()) {
      size.segments += static_cast<uint64_t>(polygon.corners_size());
    }
    size.segments += static_cast<uint64_t>(map.walls().segments_size());
    if (map.walls().has_free_space()) {
      size.cells =
          uint64_t{map.walls().free_space().width()} * uint64_t{map.walls().free_space().height()};
    }
  }
  return size;
}

v1::MapInfo map_info(const v1::Map& map) {
  v1::MapInfo info;
  info.set_name(map.name());
  info.set_size_bytes(map.ByteSizeLong());
  if (map.has_grid()) {
    info.set_kind("grid");
    info.set_width(map.grid().width());
    info.set_height(map.grid().height());
    info.set_resolution(map.grid().resolution());
  } else if (map.has_walls()) {
    info.set_kind("walls");
    info.set_walls(static_cast<uint32_t>(map_size(map).segments));
  }
  return info;
}

}  // namespace psoloc
