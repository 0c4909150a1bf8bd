#pragma once
/** @file Internal: drawing a layout's whole-area map (layout_map.h). */

#include <Eigen/Core>
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "uavnav/geometry/layout_map.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry::internal {

/** One map: its area and its obstacles (static, named after their feature). */
struct DrawnMap {
  /** Upper corner of the map's area (the layout's bounds_max), metres. */
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Zero();
  /** The features' parts, in the order of layout_map.h. */
  std::vector<Obstacle> obstacles;
};

/**
 * Map `map_index` of `spec` (spec.map must be set) over [bounds_min, bounds_max] (the area
 * drawn in it when spec.area is given), from the map stream of (spec.seed, map_index), which
 * no mission stream shares. Names are made unique against and added to `names`.
 */
DrawnMap DrawMap(const LayoutSpec& spec, const Eigen::Vector3d& bounds_min,
                 const Eigen::Vector3d& bounds_max, uint64_t map_index,
                 std::set<std::string>* names);

}  // namespace uavnav::geometry::internal
