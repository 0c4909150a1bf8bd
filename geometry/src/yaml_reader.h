#pragma once
/** @file Internal: typed reads from YAML maps with keyed errors (the scenario and layout parsers). */

#include <cmath>
#include <set>
#include <sstream>
#include <string>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "uavnav/geometry/config_error.h"

namespace uavnav::geometry::internal {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

inline std::string Describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a map";
}

inline std::string FormatNumber(double x) {
  std::ostringstream out;
  out << x;
  return out.str();
}

// Reads typed values out of YAML maps, naming `source` and the key path in every error.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw ConfigError(source_, key, what);
  }

  void RequireMap(const YAML::Node& node, const std::string& path) const {
    if (!node.IsMap()) Fail(path, "expected a map, got " + Describe(node));
  }

  // The text of a map key; a list or map as a key is bad input (yaml-cpp would throw its
  // TypedBadConversion, not a keyed error).
  std::string Key(const YAML::Node& key, const std::string& path) const {
    if (!key.IsScalar()) Fail(path, "expected a name as the key, got " + Describe(key));
    return key.Scalar();
  }

  // Every key of `node` must be in `allowed`.
  void CheckKeys(const YAML::Node& node, const std::string& path,
                 const std::set<std::string>& allowed) const {
    for (const auto& item : node) {
      const std::string key = Key(item.first, path);
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(Join(path, key), "unknown key (allowed: " + list + ")");
      }
    }
  }

  static std::string Join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }

  const YAML::Node Required(const YAML::Node& map, const std::string& path,
                            const std::string& key) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined() || node.IsNull()) Fail(Join(path, key), "missing");
    return node;
  }

  double Number(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) Fail(key, "expected a number, got " + Describe(node));
    double value;
    try {
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      Fail(key, "expected a number, got " + Describe(node));
    }
    if (!std::isfinite(value)) Fail(key, "must be finite, got " + node.Scalar());
    return value;
  }

  double Number(const YAML::Node& map, const std::string& path, const std::string& key) const {
    return Number(Required(map, path, key), Join(path, key));
  }

  double NumberOr(const YAML::Node& map, const std::string& path, const std::string& key,
                  double fallback) const {
    const YAML::Node node = map[key];
    return node.IsDefined() ? Number(node, Join(path, key)) : fallback;
  }

  double Positive(const YAML::Node& map, const std::string& path, const std::string& key) const {
    const double value = Number(map, path, key);
    if (value <= 0) Fail(Join(path, key), "must be > 0, got " + FormatNumber(value));
    return value;
  }

  int Integer(const YAML::Node& node, const std::string& key) const {
    const double value = Number(node, key);
    if (value != std::floor(value) || std::abs(value) > 1e9) {
      Fail(key, "expected an integer, got " + node.Scalar());
    }
    return static_cast<int>(value);
  }

  int PositiveIntegerOr(const YAML::Node& map, const std::string& path, const std::string& key,
                        int fallback) const {
    const YAML::Node node = map[key];
    if (!node.IsDefined()) return fallback;
    const int value = Integer(node, Join(path, key));
    if (value < 1) Fail(Join(path, key), "must be >= 1, got " + std::to_string(value));
    return value;
  }

  bool Bool(const YAML::Node& node, const std::string& key) const {
    bool value;
    if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
      Fail(key, "expected true or false, got " + Describe(node));
    }
    return value;
  }

  std::string String(const YAML::Node& map, const std::string& path,
                     const std::string& key) const {
    const YAML::Node node = Required(map, path, key);
    if (!node.IsScalar()) Fail(Join(path, key), "expected a string, got " + Describe(node));
    return node.Scalar();
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || static_cast<int>(node.size()) != N) {
      Fail(key, "expected a list of " + std::to_string(N) + " numbers, got " + Describe(node) +
                    (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = Number(node[i], key + "[" + std::to_string(i) + "]");
    return v;
  }

  Eigen::Vector3d Vector3(const YAML::Node& map, const std::string& path,
                          const std::string& key) const {
    return Vector<3>(Required(map, path, key), Join(path, key));
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

}  // namespace uavnav::geometry::internal
