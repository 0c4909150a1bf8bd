#pragma once
/** @file Internal: the scenario and layout parsers' names for core's one YAML reader. */

#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::geometry::internal {

using core::kDegToRad;
using core::FormatNumber;
/** A node as an error shows it (core::DescribeYaml). */
inline std::string Describe(const YAML::Node& node) { return core::DescribeYaml(node); }
using Reader = core::YamlReader;

}  // namespace uavnav::geometry::internal
