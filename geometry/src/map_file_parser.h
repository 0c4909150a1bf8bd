#pragma once
// Internal: the scenario's `maps:` list (map_file.h loads each entry).

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "uavnav/geometry/map_file_spec.h"
#include "uavnav/geometry/scenario.h"
#include "yaml_reader.h"

namespace uavnav::geometry::internal {

/**
 * Parses and loads every entry of `maps:` (a list), appending their obstacles to *obstacles;
 * an entry's first_obstacle is its first index there. Obstacle names join *names and must be
 * new. Relative file names are read from the folder of `source` (the scenario file).
 * @throws ConfigError for a bad entry (source, maps[k].key) or a bad file (the map file).
 */
std::vector<ScenarioMapFile> ParseMapFiles(const Reader& r, const YAML::Node& node,
                                           const std::string& source, std::set<std::string>* names,
                                           std::vector<Obstacle>* obstacles);

}  // namespace uavnav::geometry::internal
