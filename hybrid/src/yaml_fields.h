#pragma once
// Internal: the hybrid config loaders' names for core's one YAML reader (core/yaml_reader.h).

#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::hybrid::internal {

template <typename Config>
using YamlFields = core::YamlFields<Config>;
using core::LoadYamlMapFile;
using core::ReadTextFile;
using core::ResolvePath;
/** A node as an error shows it (core::DescribeYaml). */
inline std::string NodeText(const YAML::Node& node) { return core::DescribeYaml(node); }

}  // namespace uavnav::hybrid::internal
