#include "uavnav/hybrid/env_config.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>

#include "uavnav/geometry/config_error.h"

namespace uavnav::hybrid {
namespace {

using geometry::ConfigError;

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

// Range checks: each throws "<source>: <key>: <rule>, got <value>".
void RequireFinite(const std::string& source, const char* key, double value) {
  if (!std::isfinite(value)) {
    throw ConfigError(source, key, "must be finite, got " + FormatNumber(value));
  }
}
void RequirePositive(const std::string& source, const char* key, double value) {
  RequireFinite(source, key, value);
  if (!(value > 0.0)) throw ConfigError(source, key, "must be > 0, got " + FormatNumber(value));
}
void RequireNonNegative(const std::string& source, const char* key, double value) {
  RequireFinite(source, key, value);
  if (!(value >= 0.0)) throw ConfigError(source, key, "must be >= 0, got " + FormatNumber(value));
}
void RequireNonPositive(const std::string& source, const char* key, double value) {
  RequireFinite(source, key, value);
  if (!(value <= 0.0)) throw ConfigError(source, key, "must be <= 0, got " + FormatNumber(value));
}

// The scalar text of a node, for error messages.
std::string NodeText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a sequence";
  if (node.IsMap()) return "a map";
  return "null";
}

double ReadDouble(const std::string& source, const std::string& key, const YAML::Node& node) {
  if (node.IsScalar()) {
    // yaml-cpp accepts "true" etc. only for bool; a plain number converts.
    try {
      const double value = node.as<double>();
      return value;
    } catch (const YAML::Exception&) {
    }
  }
  throw ConfigError(source, key, "expected a number, got " + NodeText(node));
}

int ReadInt(const std::string& source, const std::string& key, const YAML::Node& node) {
  if (node.IsScalar()) {
    try {
      return node.as<int>();
    } catch (const YAML::Exception&) {
    }
  }
  throw ConfigError(source, key, "expected an integer, got " + NodeText(node));
}

std::string ReadString(const std::string& source, const std::string& key, const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  throw ConfigError(source, key, "expected a string, got " + NodeText(node));
}

// One YAML key: how to read it into the config.
using FieldReader = std::function<void(const std::string& source, const std::string& key,
                                       const YAML::Node& node, EnvConfig* config)>;

FieldReader DoubleField(double EnvConfig::*field) {
  return [field](const std::string& source, const std::string& key, const YAML::Node& node,
                 EnvConfig* config) { config->*field = ReadDouble(source, key, node); };
}
FieldReader IntField(int EnvConfig::*field) {
  return [field](const std::string& source, const std::string& key, const YAML::Node& node,
                 EnvConfig* config) { config->*field = ReadInt(source, key, node); };
}

const std::map<std::string, FieldReader>& FieldReaders() {
  static const std::map<std::string, FieldReader> readers = {
      {"profile",
       [](const std::string& source, const std::string& key, const YAML::Node& node,
          EnvConfig* config) {
         const std::string text = ReadString(source, key, node);
         try {
           config->profile = ParseProfile(text);
         } catch (const std::invalid_argument&) {
           throw ConfigError(source, key, "must be paper or hybrid, got '" + text + "'");
         }
       }},
      {"observation",
       [](const std::string& source, const std::string& key, const YAML::Node& node,
          EnvConfig* config) {
         const std::string text = ReadString(source, key, node);
         try {
           config->observation = ParseObservationType(text);
         } catch (const std::invalid_argument&) {
           throw ConfigError(source, key, "must be paper15 or extended27, got '" + text + "'");
         }
       }},
      {"dt", DoubleField(&EnvConfig::dt)},
      {"max_steps", IntField(&EnvConfig::max_steps)},
      {"uav_radius", DoubleField(&EnvConfig::uav_radius)},
      {"safety_distance", DoubleField(&EnvConfig::safety_distance)},
      {"caution_distance", DoubleField(&EnvConfig::caution_distance)},
      {"safety_penalty", DoubleField(&EnvConfig::safety_penalty)},
      {"contact_penalty", DoubleField(&EnvConfig::contact_penalty)},
      {"success_radius", DoubleField(&EnvConfig::success_radius)},
      {"success_bonus", DoubleField(&EnvConfig::success_bonus)},
      {"hover_window", IntField(&EnvConfig::hover_window)},
      {"hover_displacement", DoubleField(&EnvConfig::hover_displacement)},
      {"hover_penalty", DoubleField(&EnvConfig::hover_penalty)},
      {"sensing_range", DoubleField(&EnvConfig::sensing_range)},
      {"max_horizontal_speed", DoubleField(&EnvConfig::max_horizontal_speed)},
      {"min_vertical_speed", DoubleField(&EnvConfig::min_vertical_speed)},
      {"max_vertical_speed", DoubleField(&EnvConfig::max_vertical_speed)},
      {"max_accel", DoubleField(&EnvConfig::max_accel)},
      {"emergency_speed", DoubleField(&EnvConfig::emergency_speed)},
      {"emergency_accel", DoubleField(&EnvConfig::emergency_accel)},
  };
  return readers;
}

EnvConfig FromNode(const YAML::Node& root, const std::string& source) {
  EnvConfig config;
  if (!root || root.IsNull()) return config;  // an empty file: all defaults
  if (!root.IsMap()) {
    throw ConfigError(source, "", "expected a map of env settings, got " + NodeText(root));
  }
  const auto& readers = FieldReaders();
  for (const auto& entry : root) {
    const std::string key = entry.first.as<std::string>();
    const auto reader = readers.find(key);
    if (reader == readers.end()) {
      throw ConfigError(source, key, "unknown key");
    }
    reader->second(source, key, entry.second, &config);
  }
  config.Validate(source);
  return config;
}

}  // namespace

std::string ToString(Profile profile) { return profile == Profile::kPaper ? "paper" : "hybrid"; }

std::string ToString(ObservationType type) {
  return type == ObservationType::kPaper15 ? "paper15" : "extended27";
}

Profile ParseProfile(const std::string& text) {
  if (text == "paper") return Profile::kPaper;
  if (text == "hybrid") return Profile::kHybrid;
  throw std::invalid_argument("profile must be paper or hybrid, got '" + text + "'");
}

ObservationType ParseObservationType(const std::string& text) {
  if (text == "paper15") return ObservationType::kPaper15;
  if (text == "extended27") return ObservationType::kExtended27;
  throw std::invalid_argument("observation must be paper15 or extended27, got '" + text + "'");
}

void EnvConfig::Validate(const std::string& source) const {
  RequirePositive(source, "dt", dt);
  if (max_steps < 1) {
    throw ConfigError(source, "max_steps", "must be >= 1, got " + std::to_string(max_steps));
  }
  RequireNonNegative(source, "uav_radius", uav_radius);
  RequirePositive(source, "safety_distance", safety_distance);
  RequireFinite(source, "caution_distance", caution_distance);
  if (!(caution_distance >= safety_distance)) {
    throw ConfigError(source, "caution_distance",
                      "must be >= safety_distance (" + FormatNumber(safety_distance) + "), got " +
                          FormatNumber(caution_distance));
  }
  RequireNonPositive(source, "safety_penalty", safety_penalty);
  RequireNonPositive(source, "contact_penalty", contact_penalty);
  RequirePositive(source, "success_radius", success_radius);
  RequireNonNegative(source, "success_bonus", success_bonus);
  if (hover_window < 1 || hover_window > 10000) {
    throw ConfigError(source, "hover_window",
                      "must be in [1, 10000], got " + std::to_string(hover_window));
  }
  RequireNonNegative(source, "hover_displacement", hover_displacement);
  RequireNonPositive(source, "hover_penalty", hover_penalty);
  RequirePositive(source, "sensing_range", sensing_range);
  RequirePositive(source, "max_horizontal_speed", max_horizontal_speed);
  RequireFinite(source, "min_vertical_speed", min_vertical_speed);
  RequireFinite(source, "max_vertical_speed", max_vertical_speed);
  if (!(max_vertical_speed > min_vertical_speed)) {
    throw ConfigError(source, "max_vertical_speed",
                      "must be > min_vertical_speed (" + FormatNumber(min_vertical_speed) +
                          "), got " + FormatNumber(max_vertical_speed));
  }
  RequirePositive(source, "max_accel", max_accel);
  RequirePositive(source, "emergency_speed", emergency_speed);
  RequirePositive(source, "emergency_accel", emergency_accel);
}

EnvConfig LoadEnvConfig(const std::string& path) {
  std::ifstream file(path);
  if (!file) throw ConfigError(path, "", "cannot open file");
  std::stringstream text;
  text << file.rdbuf();
  return EnvConfigFromYaml(text.str(), path);
}

EnvConfig EnvConfigFromYaml(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(source, "",
                      "invalid YAML: " + e.msg + " (line " + std::to_string(e.mark.line + 1) + ")");
  }
  return FromNode(root, source);
}

}  // namespace uavnav::hybrid
