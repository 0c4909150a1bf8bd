#pragma once
/** @file Internal: parsing of a layout's `map:` section (layout_map.h). */

#include <yaml-cpp/yaml.h>

#include <memory>

#include "uavnav/geometry/layout_map.h"
#include "yaml_reader.h"

namespace uavnav::geometry::internal {

/**
 * Parses and validates `layout.map`. largest_floor_ha: the floor of the largest area the
 * layout can draw, hectares (bounds the density counts); lowest_top_m: the height of the
 * smallest area above the floor (overhangs and ceilings must fit under it).
 * @throws ConfigError("<file>", "layout.map.<key path>", ...) for any bad entry.
 */
std::shared_ptr<const MapSpec> ParseMap(const Reader& r, const YAML::Node& node,
                                        double largest_floor_ha, double lowest_top_m);

/** The most obstacles a map of `spec` can hold (for the layout's count bounds). */
int MostMapObstacles(const MapSpec& spec, double largest_floor_ha);

}  // namespace uavnav::geometry::internal
