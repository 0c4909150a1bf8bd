#pragma once
/**
 * @file
 * The one YAML reader of uavnav (scenarios, layouts, env, supervisor, training, bench and
 * sweep files): bounded loading, typed reads with the key path in every error.
 *
 * Rules, the same for every file:
 * - Loading: at most kMaxYamlBytes of text, nesting at most kMaxYamlDepth levels, no aliases
 *   (`*name`), one document; a violation is a one-line ConfigError naming the file and line.
 * - Numbers are finite decimals; `1e999`, `.inf` and `.nan` are refused.
 * - An integer field takes a number with no fractional part inside the field's range: `2`,
 *   `2.0` and `2e3` are integers, `2.5` is not (a person types numbers, and YAML's core schema
 *   would only make `2.0` a float by spelling). Literals above 2^53 must be written as integers.
 * - Errors name nested keys as `a.b[3].c`.
 */

#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "uavnav/core/config_error.h"
#include "uavnav/core/enum_names.h"

namespace uavnav::core {

/** Largest YAML text a loader reads, bytes. */
constexpr size_t kMaxYamlBytes = 16u << 20;
/** Deepest nesting of lists and maps a loader accepts. */
constexpr int kMaxYamlDepth = 64;

/** Degrees to radians (YAML angles are in degrees, the code's in radians). */
constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/** How a node reads in an error: `'text'`, "a list", "a map" or "nothing". */
std::string DescribeYaml(const YAML::Node& node);

/**
 * `text` as a YAML scalar that loads back as exactly `text`. As it is when it is a plain word
 * (letters, digits, `_`, `.`, `-`, starting with a letter or `_`, and not null/true/false/...),
 * else double-quoted with `"`, `\` and control characters escaped. For writers of YAML files.
 */
std::string YamlScalar(const std::string& text);

/**
 * Parses YAML text within the limits above.
 * @throws ConfigError "<source>: YAML syntax error at line N: ...", or a limit's one-line error.
 */
YAML::Node LoadYamlText(const std::string& text, const std::string& source);

/** The whole file as text. @throws ConfigError when it cannot be read or exceeds kMaxYamlBytes. */
std::string ReadTextFile(const std::string& path);

/** ReadTextFile, then LoadYamlText. */
YAML::Node LoadYamlFile(const std::string& path);

/** LoadYamlFile for a document that must be a map. @throws ConfigError for anything else. */
YAML::Node LoadYamlMapFile(const std::string& path);

/** `path` relative to `base_dir` unless it is absolute or empty. */
std::string ResolvePath(const std::string& base_dir, const std::string& path);

/**
 * The text of a map key. A list or map as a key is bad input: a ConfigError
 * "<source>: <path>: expected a name as the key, got a list" (`path` names the map).
 */
std::string YamlKey(const YAML::Node& key, const std::string& source, const std::string& path);

/**
 * A scalar's value as a finite number with no fractional part, if it is one (the rule in the
 * file comment); the caller checks the range.
 */
std::optional<double> YamlIntegralNumber(const YAML::Node& node);

/**
 * A list of training seeds (`seeds: [1, 2, 3]`): a non-empty list of distinct integers >= 0.
 * @throws ConfigError(source, key, "expected a list of distinct integers >= 0, got <flow YAML>").
 */
std::vector<int64_t> YamlSeedList(const YAML::Node& node, const std::string& source,
                                  const std::string& key);

/** The integer a scalar spells, if it is one within the range of T. */
template <typename T>
std::optional<T> YamlInteger(const YAML::Node& node) {
  static_assert(std::is_integral_v<T>);
  if (!node.IsScalar()) return std::nullopt;
  const std::string& text = node.Scalar();
  if (std::is_unsigned_v<T> && text.find('-') != std::string::npos) return std::nullopt;
  // Integer literals exactly (also above 2^53); other spellings (`2.0`, `2e3`) by their value.
  T exact;
  if (YAML::convert<T>::decode(node, exact)) return exact;
  const std::optional<double> value = YamlIntegralNumber(node);
  // The limits as doubles: max() rounds up to 2^63 or 2^64, which is itself out of range.
  if (!value || *value < static_cast<double>(std::numeric_limits<T>::min()) ||
      *value >= static_cast<double>(std::numeric_limits<T>::max())) {
    return std::nullopt;
  }
  return static_cast<T>(*value);
}

/**
 * Reads typed values out of YAML maps, naming the source and the key path in every error. Used
 * where a file's shape is more than a flat map (scenarios, layouts, bench methods).
 */
class YamlReader {
 public:
  /** A reader whose errors name `source` (a file name, or a description of the input). */
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  /** Throws ConfigError(source, key, what). */
  [[noreturn]] void Fail(const std::string& key, const std::string& what) const {
    throw ConfigError(source_, key, what);
  }

  /** @throws ConfigError "<path>: expected a map, got ..." unless `node` is a map. */
  void RequireMap(const YAML::Node& node, const std::string& path) const;

  /** The text of a key of the map at `path` (YamlKey). */
  std::string Key(const YAML::Node& key, const std::string& path) const {
    return YamlKey(key, source_, path);
  }

  /** Every key of `node` must be in `allowed`. */
  void CheckKeys(const YAML::Node& node, const std::string& path,
                 const std::set<std::string>& allowed) const;

  /** JoinKey(path, key): `path.key`. */
  static std::string Join(const std::string& path, const std::string& key) {
    return JoinKey(path, key);
  }

  /** The value of `key` in `map`. @throws ConfigError "<path>.<key>: missing" if absent or null. */
  const YAML::Node Required(const YAML::Node& map, const std::string& path,
                            const std::string& key) const;

  /** A finite number. @throws ConfigError naming `key` for anything else. */
  double Number(const YAML::Node& node, const std::string& key) const;
  /** Number of the required `key` of `map`. */
  double Number(const YAML::Node& map, const std::string& path, const std::string& key) const {
    return Number(Required(map, path, key), Join(path, key));
  }
  /** Number of `key` of `map`, `fallback` when the key is absent. */
  double NumberOr(const YAML::Node& map, const std::string& path, const std::string& key,
                  double fallback) const {
    const YAML::Node node = map[key];
    return node.IsDefined() ? Number(node, Join(path, key)) : fallback;
  }
  /** Number of the required `key` of `map`, which must be > 0. */
  double Positive(const YAML::Node& map, const std::string& path, const std::string& key) const;

  /** An int in [-1e9, 1e9] ("expected an integer, got 2.5"). */
  int Integer(const YAML::Node& node, const std::string& key) const;
  /** Integer of `key` of `map`, which must be >= 1; `fallback` when the key is absent. */
  int PositiveIntegerOr(const YAML::Node& map, const std::string& path, const std::string& key,
                        int fallback) const;

  /** `true` or `false` (YAML's spellings of them). @throws ConfigError for anything else. */
  bool Bool(const YAML::Node& node, const std::string& key) const;

  /** The scalar text of the required `key` of `map`. @throws ConfigError for a list or map. */
  std::string String(const YAML::Node& map, const std::string& path, const std::string& key) const;

  /** A list of exactly N finite numbers. @throws ConfigError naming `key` for anything else. */
  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence() || static_cast<int>(node.size()) != N) {
      Fail(key, "expected a list of " + std::to_string(N) + " numbers, got " + DescribeYaml(node) +
                    (node.IsSequence() ? " of " + std::to_string(node.size()) : ""));
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i) v[i] = Number(node[i], IndexKey(key, i));
    return v;
  }

  /** Vector<3> of the required `key` of `map`. */
  Eigen::Vector3d Vector3(const YAML::Node& map, const std::string& path,
                          const std::string& key) const {
    return Vector<3>(Required(map, path, key), Join(path, key));
  }

  /** The source its errors name. */
  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

/**
 * The fields of a flat config struct a YAML map may set: key → reader (and writer, for a
 * canonical text form). Errors are "<source>: <section>.<key>: <what>, got '<value>'".
 */
template <typename Config>
class YamlFields {
 public:
  /** Reads `node` (at key path `key` of `source`) into its field of `config`. */
  using Reader = std::function<void(const std::string& source, const std::string& key,
                                    const YAML::Node& node, Config* config)>;

  /** A finite number. */
  YamlFields& Double(const std::string& key, double Config::*field) {
    writers_[key] = [field](const Config& c) { return FormatDoubleExact(c.*field); };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) { c->*field = YamlReader(source).Number(n, k); };
    return *this;
  }
  /** An int: Integer for `int` fields. */
  YamlFields& Int(const std::string& key, int Config::*field) { return Integer(key, field); }
  /** Any integer type (int64_t, uint64_t, ...): rejects fractions and out-of-range values. */
  template <typename T>
  YamlFields& Integer(const std::string& key, T Config::*field) {
    writers_[key] = [field](const Config& c) { return std::to_string(c.*field); };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      const std::optional<T> value = YamlInteger<T>(n);
      if (!value) throw ConfigError(source, k, "expected an integer, got " + DescribeYaml(n));
      c->*field = *value;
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
        const std::optional<int> value = YamlInteger<int>(n[i]);
        ok = value && *value > 0;
        if (ok) values.push_back(*value);
      }
      if (!ok) {
        throw ConfigError(source, k, "expected a list of positive integers, got " + DescribeYaml(n));
      }
      c->*field = values;
    };
    return *this;
  }
  /** `true` or `false`. */
  YamlFields& Bool(const std::string& key, bool Config::*field) {
    writers_[key] = [field](const Config& c) { return std::string(c.*field ? "true" : "false"); };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) { c->*field = YamlReader(source).Bool(n, k); };
    return *this;
  }
  /** A scalar's text. */
  YamlFields& String(const std::string& key, std::string Config::*field) {
    writers_[key] = [field](const Config& c) { return c.*field; };
    readers_[key] = [field](const std::string& source, const std::string& k, const YAML::Node& n,
                            Config* c) {
      if (!n.IsScalar()) throw ConfigError(source, k, "expected a string, got " + DescribeYaml(n));
      c->*field = n.Scalar();
    };
    return *this;
  }
  /** A name of `names` ("must be a or b, got 'c'"). */
  template <typename T>
  YamlFields& Enum(const std::string& key, T Config::*field, const EnumNames<T>& names) {
    writers_[key] = [field, &names](const Config& c) { return names.ToString(c.*field); };
    readers_[key] = [field, &names](const std::string& source, const std::string& k,
                                    const YAML::Node& n, Config* c) {
      if (!n.IsScalar() || !names.Contains(n.Scalar())) {
        throw ConfigError(source, k, "must be " + names.Choices() + ", got " + DescribeYaml(n));
      }
      c->*field = names.Parse(n.Scalar());
    };
    return *this;
  }
  /** A field read by `reader` itself (for shapes the other kinds do not cover). */
  YamlFields& Custom(const std::string& key, Reader reader) {
    readers_[key] = std::move(reader);
    return *this;
  }
  /**
   * A key that no longer belongs to this file: reading it fails with "<key>: <why>" (say where
   * the setting lives now); it is not listed among the allowed keys.
   */
  YamlFields& Retired(const std::string& key, std::string why) {
    retired_[key] = std::move(why);
    return *this;
  }

  /**
   * Reads every key of `root` (a map, or empty for all defaults) into `config`; errors name
   * keys as "<section>.<key>" when `section` is given.
   */
  void Read(const YAML::Node& root, const std::string& source, Config* config,
            const std::string& section = "") const {
    if (!root || root.IsNull()) return;
    if (!root.IsMap()) throw ConfigError(source, section, "expected a map, got " + DescribeYaml(root));
    for (const auto& item : root) {
      const std::string name = YamlKey(item.first, source, section);
      const std::string key = JoinKey(section, name);
      if (const auto retired = retired_.find(name); retired != retired_.end()) {
        throw ConfigError(source, key, retired->second);
      }
      const auto it = readers_.find(name);
      if (it == readers_.end()) {
        std::string allowed;
        for (const auto& entry : readers_) allowed += (allowed.empty() ? "" : ", ") + entry.first;
        throw ConfigError(source, key, "unknown key (allowed: " + allowed + ")");
      }
      it->second(source, key, item.second, config);
    }
  }

  /**
   * Every registered field of `config` as key → text (numbers round-trip, in at most 17
   * digits), in key order: a canonical form of the config that a new field joins by being
   * registered.
   */
  std::map<std::string, std::string> Values(const Config& config) const {
    std::map<std::string, std::string> values;
    for (const auto& [key, write] : writers_) values[key] = write(config);
    return values;
  }

  /** LoadYamlText, then Read. */
  void ReadText(const std::string& text, const std::string& source, Config* config) const {
    Read(LoadYamlText(text, source), source, config);
  }

 private:
  std::map<std::string, Reader> readers_;
  std::map<std::string, std::string> retired_;
  std::map<std::string, std::function<std::string(const Config&)>> writers_;
};

}  // namespace uavnav::core
