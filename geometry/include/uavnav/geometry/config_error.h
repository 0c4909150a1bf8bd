#pragma once
/** @file The exception for bad input in files and at public API boundaries. */

#include <stdexcept>
#include <string>

namespace uavnav::geometry {

/**
 * Bad input: a config or scenario file, a flag, or an argument at a public API. The message
 * names the source (file), the key path and the offending value, e.g.
 * `paper_test.yaml: dynamic_obstacles[3].radius: must be > 0, got -1`.
 */
class ConfigError : public std::invalid_argument {
 public:
  /** Builds "<source>: <key>: <what>"; an empty key is left out. */
  ConfigError(const std::string& source, const std::string& key, const std::string& what)
      : std::invalid_argument(source + ": " + (key.empty() ? "" : key + ": ") + what) {}
};

}  // namespace uavnav::geometry
