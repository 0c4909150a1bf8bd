#pragma once
/** @file Small parsing and printing helpers shared by the subcommands. */

#include <iostream>
#include <string>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace uavnav::apps {

using Json = nlohmann::ordered_json;

/**
 * Parses "x,y,z" into a vector.
 * @throws geometry::ConfigError naming the flag and the text when it is not three finite numbers.
 */
Eigen::Vector3d ParsePoint(const std::string& flag, const std::string& text);

/** [x, y, z] as a JSON array. */
Json ToJson(const Eigen::Vector3d& v);

/** Prints JSON (pretty, 2 spaces) to stdout. */
void PrintJson(const Json& json);

}  // namespace uavnav::apps
