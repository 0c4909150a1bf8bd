#pragma once
// Internal: reads a flat YAML map into a config struct, one named field at a time, with errors
// "<source>: <key>: <what>, got <value>" (STYLE.md tier 1). Used by the hybrid config loaders.

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "uavnav/geometry/config_error.h"

namespace uavnav::hybrid::internal {

inline std::string NodeText(const YAML::Node& node) {
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a map";
  return "nothing";
}

/**
 * The text of a map key; a list or map as a key is bad input (yaml-cpp would throw its
 * TypedBadConversion, not a keyed error). `path` names the map in the error.
 */
inline std::string KeyText(const YAML::Node& key, const std::string& source,
                           const std::string& path) {
  if (!key.IsScalar()) {
    throw geometry::ConfigError(source, path, "expected a name as the key, got " + NodeText(key));
  }
  return key.Scalar();
}

/** The fields of Config a YAML map may set: key → reader. */
template <typename Config>
class YamlFields {
 public:
  using Reader = std::function<void(const std::string& source, const std::string& key,
                                    const YAML::Node& node, Config* config)>;

  YamlFields& Double(const std::string& key, double Config::*field) {
    writers_[key] = [field](const Config& c) { return FormatDouble(c.*field); };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      double value = 0;
      bool ok = n.IsScalar();
      if (ok) {
        try {
          value = n.as<double>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok) throw geometry::ConfigError(source, k, "expected a number, got " + NodeText(n));
      if (!std::isfinite(value)) {
        throw geometry::ConfigError(source, k, "must be finite, got " + n.Scalar());
      }
      c->*field = value;
    };
    return *this;
  }
  YamlFields& Int(const std::string& key, int Config::*field) {
    writers_[key] = [field](const Config& c) { return std::to_string(c.*field); };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      try {
        if (n.IsScalar()) {
          c->*field = n.as<int>();
          return;
        }
      } catch (const YAML::Exception&) {
      }
      throw geometry::ConfigError(source, k, "expected an integer, got " + NodeText(n));
    };
    return *this;
  }
  /** Any integer type (int64_t, uint64_t, ...): rejects fractions and out-of-range values. */
  template <typename T>
  YamlFields& Integer(const std::string& key, T Config::*field) {
    writers_[key] = [field](const Config& c) { return std::to_string(c.*field); };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      try {
        if (n.IsScalar()) {
          c->*field = n.as<T>();
          return;
        }
      } catch (const YAML::Exception&) {
      }
      throw geometry::ConfigError(source, k, "expected an integer, got " + NodeText(n));
    };
    return *this;
  }
  /** A list of positive integers, e.g. hidden layer sizes. */
  YamlFields& PositiveIntList(const std::string& key, std::vector<int> Config::*field) {
    writers_[key] = [field](const Config& c) {
      std::string text = "[";
      for (size_t i = 0; i < (c.*field).size(); ++i) {
        text += (i ? ", " : "") + std::to_string((c.*field)[i]);
      }
      return text + "]";
    };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      std::vector<int> values;
      bool ok = n.IsSequence() && n.size() > 0;
      for (size_t i = 0; ok && i < n.size(); ++i) {
        try {
          values.push_back(n[i].as<int>());
          ok = values.back() > 0;
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok) {
        throw geometry::ConfigError(source, k, "expected a list of positive integers, got " + NodeText(n));
      }
      c->*field = values;
    };
    return *this;
  }
  YamlFields& Bool(const std::string& key, bool Config::*field) {
    writers_[key] = [field](const Config& c) { return std::string(c.*field ? "true" : "false"); };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      bool value;
      if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value)) {
        throw geometry::ConfigError(source, k, "expected true or false, got " + NodeText(n));
      }
      c->*field = value;
    };
    return *this;
  }
  YamlFields& String(const std::string& key, std::string Config::*field) {
    writers_[key] = [field](const Config& c) { return c.*field; };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      if (!n.IsScalar()) {
        throw geometry::ConfigError(source, k, "expected a string, got " + NodeText(n));
      }
      c->*field = n.Scalar();
    };
    return *this;
  }
  /**
   * A string mapped through `parse`, which throws std::invalid_argument with the choices;
   * `format` gives the value's name for Values() (without it, the enumerator's number).
   */
  template <typename T>
  YamlFields& Enum(const std::string& key, T Config::*field,
                   std::function<T(const std::string&)> parse, const std::string& choices,
                   std::function<std::string(T)> format = {}) {
    writers_[key] = [field, format](const Config& c) {
      return format ? format(c.*field) : std::to_string(static_cast<long long>(c.*field));
    };
    readers_[key] = [field, parse, choices](const std::string& source, const std::string& k,
                                            const YAML::Node& n, Config* c) {
      if (n.IsScalar()) {
        try {
          c->*field = parse(n.Scalar());
          return;
        } catch (const std::invalid_argument&) {
        }
      }
      throw geometry::ConfigError(source, k, "must be " + choices + ", got " + NodeText(n));
    };
    return *this;
  }

  /**
   * Reads every key of `root` (a map, or empty for all defaults) into `config`; errors name
   * keys as "<section>.<key>" when `section` is given.
   */
  void Read(const YAML::Node& root, const std::string& source, Config* config,
            const std::string& section = "") const {
    if (!root || root.IsNull()) return;
    if (!root.IsMap()) {
      throw geometry::ConfigError(source, section, "expected a map, got " + NodeText(root));
    }
    for (const auto& item : root) {
      const std::string name = KeyText(item.first, source, section);
      const std::string key = section.empty() ? name : section + "." + name;
      const auto it = readers_.find(name);
      if (it == readers_.end()) {
        std::string allowed;
        for (const auto& entry : readers_) allowed += (allowed.empty() ? "" : ", ") + entry.first;
        throw geometry::ConfigError(source, key, "unknown key (allowed: " + allowed + ")");
      }
      it->second(source, key, item.second, config);
    }
  }

  /** A field read by `reader` itself (for shapes the other kinds do not cover). */
  YamlFields& Custom(const std::string& key, Reader reader) {
    readers_[key] = std::move(reader);
    return *this;
  }

  /**
   * Every registered field of `config` as key → text (numbers round-trip, in at most 17 digits), in key
   * order: a canonical form of the config that a new field joins by being registered.
   */
  std::map<std::string, std::string> Values(const Config& config) const {
    std::map<std::string, std::string> values;
    for (const auto& [key, write] : writers_) values[key] = write(config);
    return values;
  }

  /** Parses YAML text, then Read. */
  void ReadText(const std::string& text, const std::string& source, Config* config) const {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      throw geometry::ConfigError(source, "",
                                  "YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                                      ": " + e.msg);
    }
    Read(root, source, config);
  }

 private:
  // The shortest of %.15g .. %.17g that reads back as the same double.
  static std::string FormatDouble(double value) {
    char text[40];
    for (int digits = 15; digits <= 17; ++digits) {
      std::snprintf(text, sizeof(text), "%.*g", digits, value);
      if (std::strtod(text, nullptr) == value) break;
    }
    return text;
  }

  std::map<std::string, Reader> readers_;
  std::map<std::string, std::function<std::string(const Config&)>> writers_;
};

/** The whole file as text. @throws geometry::ConfigError when it cannot be read. */
inline std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) {
    throw geometry::ConfigError(path, "", std::string("cannot read file: ") + std::strerror(errno));
  }
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/**
 * Reads and parses a YAML file whose document must be a map.
 * @throws geometry::ConfigError for an unreadable file, bad YAML or a non-map document.
 */
inline YAML::Node LoadYamlMapFile(const std::string& path) {
  const std::string text = ReadTextFile(path);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw geometry::ConfigError(path, "", "YAML syntax error at line " +
                                              std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw geometry::ConfigError(path, "", "expected a map, got " + NodeText(root));
  return root;
}

/** `path` relative to `base_dir` unless it is absolute or empty. */
inline std::string ResolvePath(const std::string& base_dir, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

}  // namespace uavnav::hybrid::internal
