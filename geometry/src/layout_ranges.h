#pragma once
/**
 * @file Internal: the readers of the ranges a `layout:` section is made of (a number or
 * [min, max], per-axis <key>_min / <key>_max, point boxes), with keyed errors.
 */

#include <string>

#include <yaml-cpp/yaml.h>

#include "uavnav/geometry/layout.h"
#include "yaml_reader.h"

namespace uavnav::geometry::internal::ranges {

/** "[a, b]" as an error shows a range. */
std::string RangeText(double a, double b);

/** What a range's lower end must satisfy. */
enum class Bound { kAny, kNonNegative, kPositive };

/** Fails `key` when `value` breaks `bound`. */
void CheckBound(const Reader& r, const std::string& key, double value, Bound bound);

/** A number (a fixed value) or a list [min, max] with min <= max. */
Range ReadRange(const Reader& r, const YAML::Node& map, const std::string& path,
                const std::string& key, Bound bound);
/** ReadRange, or `fallback` when the key is absent. */
Range ReadRangeOr(const Reader& r, const YAML::Node& map, const std::string& path,
                  const std::string& key, Bound bound, Range fallback);

/**
 * Bounds on the counts a layout may ask for: the work and memory of a layout grow with them,
 * so a typo (count: 1e9) must be an error, not an allocation or a hang.
 */
constexpr int kMaxLayoutObstacles = 1000;  // per static shape kind, and moving
constexpr int kMaxLayoutAttempts = 100000;
constexpr int kMaxSamplesPerPeriod = 1000000;

/** Fails `key` when value > most. */
void RequireAtMost(const Reader& r, const std::string& key, int value, int most);

/** An integer or a list [min, max] of integers, min >= lowest. */
IntRange ReadIntRange(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& key, int lowest);
/** ReadIntRange, or `fallback` when the key is absent. */
IntRange ReadIntRangeOr(const Reader& r, const YAML::Node& map, const std::string& path,
                        const std::string& key, int lowest, IntRange fallback);

/** `<prefix>_min` and `<prefix>_max`, per axis min <= max. */
BoxRange ReadBoxRange(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& prefix, Bound bound);

/** {min: [x, y, z], max: [x, y, z]} within the bounds and above min_altitude. */
BoxRange ReadPointBox(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& key, const Eigen::Vector3d& bounds_min,
                      const Eigen::Vector3d& bounds_max, double min_altitude);

}  // namespace uavnav::geometry::internal::ranges
