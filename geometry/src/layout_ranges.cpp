#include "layout_ranges.h"

#include <algorithm>

namespace uavnav::geometry::internal::ranges {

std::string RangeText(double a, double b) {
  return "[" + FormatNumber(a) + ", " + FormatNumber(b) + "]";
}

void CheckBound(const Reader& r, const std::string& key, double value, Bound bound) {
  if (bound == Bound::kPositive && !(value > 0)) {
    r.Fail(key, "must be > 0, got " + FormatNumber(value));
  }
  if (bound == Bound::kNonNegative && !(value >= 0)) {
    r.Fail(key, "must be >= 0, got " + FormatNumber(value));
  }
}

Range ReadRange(const Reader& r, const YAML::Node& map, const std::string& path,
                const std::string& key, Bound bound) {
  const std::string full = Reader::Join(path, key);
  const YAML::Node node = r.Required(map, path, key);
  Range range;
  if (node.IsScalar()) {
    range.min = range.max = r.Number(node, full);
  } else if (node.IsSequence() && node.size() == 2) {
    range.min = r.Number(node[0], full + "[0]");
    range.max = r.Number(node[1], full + "[1]");
  } else {
    r.Fail(full, "expected a number or a list [min, max], got " + internal::Describe(node) +
                     (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
  }
  if (range.min > range.max) {
    r.Fail(full, "empty range: min > max, got " + RangeText(range.min, range.max));
  }
  CheckBound(r, full, range.min, bound);
  return range;
}

Range ReadRangeOr(const Reader& r, const YAML::Node& map, const std::string& path,
                  const std::string& key, Bound bound, Range fallback) {
  return map[key].IsDefined() ? ReadRange(r, map, path, key, bound) : fallback;
}

void RequireAtMost(const Reader& r, const std::string& key, int value, int most) {
  if (value > most) {
    r.Fail(key, "must be <= " + std::to_string(most) + ", got " + std::to_string(value));
  }
}

IntRange ReadIntRange(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& key, int lowest) {
  const std::string full = Reader::Join(path, key);
  const YAML::Node node = r.Required(map, path, key);
  IntRange range;
  if (node.IsScalar()) {
    range.min = range.max = r.Integer(node, full);
  } else if (node.IsSequence() && node.size() == 2) {
    range.min = r.Integer(node[0], full + "[0]");
    range.max = r.Integer(node[1], full + "[1]");
  } else {
    r.Fail(full, "expected an integer or a list [min, max], got " + internal::Describe(node) +
                     (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
  }
  if (range.min > range.max) {
    r.Fail(full, "empty range: min > max, got " + RangeText(range.min, range.max));
  }
  if (range.min < lowest) {
    r.Fail(full, "must be >= " + std::to_string(lowest) + ", got " + std::to_string(range.min));
  }
  return range;
}

IntRange ReadIntRangeOr(const Reader& r, const YAML::Node& map, const std::string& path,
                        const std::string& key, int lowest, IntRange fallback) {
  return map[key].IsDefined() ? ReadIntRange(r, map, path, key, lowest) : fallback;
}

BoxRange ReadBoxRange(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& prefix, Bound bound) {
  BoxRange box;
  box.min = r.Vector3(map, path, prefix + "_min");
  box.max = r.Vector3(map, path, prefix + "_max");
  const std::string key_min = Reader::Join(path, prefix + "_min");
  for (int i = 0; i < 3; ++i) {
    if (box.min[i] > box.max[i]) {
      r.Fail(key_min, "empty range: " + prefix + "_min[" + std::to_string(i) + "] > " + prefix +
                          "_max[" + std::to_string(i) + "], got " +
                          RangeText(box.min[i], box.max[i]));
    }
    CheckBound(r, key_min + "[" + std::to_string(i) + "]", box.min[i], bound);
  }
  return box;
}

BoxRange ReadPointBox(const Reader& r, const YAML::Node& map, const std::string& path,
                      const std::string& key, const Eigen::Vector3d& bounds_min,
                      const Eigen::Vector3d& bounds_max, double min_altitude) {
  const std::string full = Reader::Join(path, key);
  const YAML::Node node = map[key];
  r.RequireMap(node, full);
  r.CheckKeys(node, full, {"min", "max"});
  BoxRange box;
  box.min = r.Vector3(node, full, "min");
  box.max = r.Vector3(node, full, "max");
  for (int i = 0; i < 3; ++i) {
    if (box.min[i] > box.max[i]) {
      r.Fail(full + ".min", "empty range: min[" + std::to_string(i) + "] > max[" +
                                std::to_string(i) + "], got " + RangeText(box.min[i], box.max[i]));
    }
  }
  Eigen::Vector3d low = bounds_min;
  low.z() = std::max(low.z(), min_altitude);
  if ((box.min.array() < low.array()).any()) {
    r.Fail(full + ".min", "outside the bounds (or below min_altitude)");
  }
  if ((box.max.array() > bounds_max.array()).any()) r.Fail(full + ".max", "outside the bounds");
  return box;
}

}  // namespace uavnav::geometry::internal::ranges
