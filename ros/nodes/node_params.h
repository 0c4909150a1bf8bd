#pragma once
/**
 * @file
 * Reading the nodes' private parameters (rosparam), with errors that name the parameter.
 */

#include <ros/node_handle.h>

#include <optional>
#include <string>

#include "uavnav/core/config_error.h"

namespace uavnav::ros {

/** The private parameter `key`, or `fallback` when it is not set. */
template <typename T>
T Param(const ::ros::NodeHandle& private_handle, const std::string& key, const T& fallback) {
  T value = fallback;
  if (private_handle.hasParam(key) && !private_handle.getParam(key, value)) {
    throw core::ConfigError("rosparam", "~" + key, "has the wrong type");
  }
  return value;
}

/** The private string parameter `key`. @throws core::ConfigError when it is not set or empty. */
inline std::string RequiredParam(const ::ros::NodeHandle& private_handle, const std::string& key) {
  const std::string value = Param<std::string>(private_handle, key, "");
  if (value.empty()) throw core::ConfigError("rosparam", "~" + key, "is required");
  return value;
}

/** The private integer parameter `key` as a seed (>= 0), or nullopt when it is not set. */
inline std::optional<uint64_t> SeedParam(const ::ros::NodeHandle& private_handle,
                                         const std::string& key) {
  if (!private_handle.hasParam(key)) return std::nullopt;
  const int seed = Param<int>(private_handle, key, 0);
  if (seed < 0)
    throw core::ConfigError("rosparam", "~" + key, "must be >= 0, got " + std::to_string(seed));
  return static_cast<uint64_t>(seed);
}

}  // namespace uavnav::ros
