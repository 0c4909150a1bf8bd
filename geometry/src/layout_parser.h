#pragma once
/** @file Internal: parsing of a scenario's `layout:` section (defined in layout.cpp). */

#include <yaml-cpp/yaml.h>

#include "uavnav/geometry/layout.h"
#include "yaml_reader.h"

namespace uavnav::geometry::internal {

/**
 * Parses and validates `layout:`. fixed_static / fixed_dynamic: the file's own obstacle
 * counts (they count towards the cut constraint and the episode's dynamic_count); the
 * start and goal boxes must lie within the bounds, above min_altitude.
 * @throws ConfigError("<file>", "layout.<key path>", ...) for any bad entry.
 */
LayoutSpec ParseLayout(const Reader& r, const YAML::Node& node, int fixed_static, int fixed_dynamic,
                       const Eigen::Vector3d& bounds_min, const Eigen::Vector3d& bounds_max,
                       double min_altitude);

}  // namespace uavnav::geometry::internal
