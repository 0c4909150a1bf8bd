#include "uavnav/core/yaml_reader.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

namespace uavnav::core {
namespace {

std::string Line(const YAML::Mark& mark) { return std::to_string(mark.line + 1); }

struct LimitExceeded {
  std::string what;
};

// A first pass over the events: refuses aliases, nesting deeper than kMaxYamlDepth and
// duplicate keys before the node tree is built (yaml-cpp resolves an alias into a shared node,
// so a file of a few lines can stand for an exponentially large tree; and of two equal keys it
// keeps one without a word, so `episodes: 10` ... `episodes: 2000` would silently pick one).
class LimitChecker : public YAML::EventHandler {
 public:
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { Item(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override {
    throw LimitExceeded{"YAML aliases (*name) are not supported, found one at line " + Line(mark)};
  }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    Item(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Enter(mark, false);
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Enter(mark, true);
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool is_map = false;
    bool expect_key = true;  // a map's items alternate: key, value
    std::set<std::string> keys;
  };

  // A node inside the current collection; `scalar` is its text when it is a scalar.
  void Item(const YAML::Mark& mark, const std::string* scalar) {
    if (frames_.empty() || !frames_.back().is_map) return;
    Frame& map = frames_.back();
    if (map.expect_key && scalar && !map.keys.insert(*scalar).second) {
      throw LimitExceeded{"duplicate key '" + *scalar + "' at line " + Line(mark)};
    }
    map.expect_key = !map.expect_key;
  }
  void Enter(const YAML::Mark& mark, bool is_map) {
    Item(mark, nullptr);  // a list or map as a key is refused later, with its key path
    if (static_cast<int>(frames_.size()) >= kMaxYamlDepth) {
      throw LimitExceeded{"nesting deeper than " + std::to_string(kMaxYamlDepth) +
                          " levels at line " + Line(mark)};
    }
    frames_.push_back(Frame{is_map, true, {}});
  }
  std::vector<Frame> frames_;
};

}  // namespace

std::string DescribeYaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsScalar()) return "'" + node.Scalar() + "'";
  if (node.IsSequence()) return "a list";
  return "a map";
}

std::string YamlScalar(const std::string& text) {
  static const std::set<std::string> kReserved = {"null", "Null", "NULL", "true", "True", "TRUE",
                                                  "false", "False", "FALSE", "yes", "Yes", "YES",
                                                  "no", "No", "NO", "on", "On", "ON",
                                                  "off", "Off", "OFF", "y", "Y", "n", "N"};
  bool plain = !text.empty() && (std::isalpha(static_cast<unsigned char>(text[0])) || text[0] == '_') &&
               kReserved.count(text) == 0;
  for (char c : text) {
    plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '.' || c == '-');
  }
  if (plain) return text;
  std::string out = "\"";
  for (char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof(escaped), "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;  // UTF-8 bytes pass through
    }
  }
  return out + "\"";
}

YAML::Node LoadYamlText(const std::string& text, const std::string& source) {
  if (text.size() > kMaxYamlBytes) {
    throw ConfigError(source, "", "file is " + std::to_string(text.size()) +
                                      " bytes, more than the " + std::to_string(kMaxYamlBytes) +
                                      " a YAML file may have");
  }
  if (text.find('\0') != std::string::npos) {
    throw ConfigError(source, "", "not a YAML text file (holds a NUL byte)");
  }
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    LimitChecker checker;
    int documents = 0;
    while (parser.HandleNextDocument(checker)) {
      if (++documents > 1) throw ConfigError(source, "", "holds more than one YAML document");
    }
    return YAML::Load(text);
  } catch (const LimitExceeded& e) {
    throw ConfigError(source, "", e.what);
  } catch (const YAML::Exception& e) {
    std::string message = e.msg;
    if (message.empty()) message = "unreadable";
    throw ConfigError(source, "", "YAML syntax error at line " + Line(e.mark) + ": " + message);
  }
}

std::string ReadTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", std::string("cannot read file: ") + std::strerror(errno));
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxYamlBytes) {
    throw ConfigError(path, "", "file is " + std::to_string(size) + " bytes, more than the " +
                                    std::to_string(kMaxYamlBytes) + " a YAML file may have");
  }
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, "", "cannot read file: read error");
  return text.str();
}

YAML::Node LoadYamlFile(const std::string& path) { return LoadYamlText(ReadTextFile(path), path); }

YAML::Node LoadYamlMapFile(const std::string& path) {
  const YAML::Node root = LoadYamlFile(path);
  if (!root.IsMap()) throw ConfigError(path, "", "expected a map, got " + DescribeYaml(root));
  return root;
}

std::string ResolvePath(const std::string& base_dir, const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty() || fs::path(path).is_absolute()) return path;
  return (fs::path(base_dir) / path).lexically_normal().string();
}

std::string YamlKey(const YAML::Node& key, const std::string& source, const std::string& path) {
  // yaml-cpp's own conversion would throw its TypedBadConversion, not a keyed error.
  if (!key.IsScalar()) {
    throw ConfigError(source, path, "expected a name as the key, got " + DescribeYaml(key));
  }
  return key.Scalar();
}

std::optional<double> YamlIntegralNumber(const YAML::Node& node) {
  if (!node.IsScalar()) return std::nullopt;
  double value;
  if (!YAML::convert<double>::decode(node, value)) return std::nullopt;
  if (!std::isfinite(value) || value != std::floor(value)) return std::nullopt;
  return value;
}

void YamlReader::RequireMap(const YAML::Node& node, const std::string& path) const {
  if (!node.IsMap()) Fail(path, "expected a map, got " + DescribeYaml(node));
}

void YamlReader::CheckKeys(const YAML::Node& node, const std::string& path,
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

const YAML::Node YamlReader::Required(const YAML::Node& map, const std::string& path,
                                      const std::string& key) const {
  const YAML::Node node = map[key];
  if (!node.IsDefined() || node.IsNull()) Fail(Join(path, key), "missing");
  return node;
}

double YamlReader::Number(const YAML::Node& node, const std::string& key) const {
  double value;
  if (!node.IsScalar() || !YAML::convert<double>::decode(node, value)) {
    Fail(key, "expected a number, got " + DescribeYaml(node));
  }
  if (!std::isfinite(value)) Fail(key, "must be finite, got " + node.Scalar());
  return value;
}

double YamlReader::Positive(const YAML::Node& map, const std::string& path,
                            const std::string& key) const {
  const double value = Number(map, path, key);
  if (value <= 0) Fail(Join(path, key), "must be > 0, got " + FormatNumber(value));
  return value;
}

int YamlReader::Integer(const YAML::Node& node, const std::string& key) const {
  const double value = Number(node, key);
  if (value != std::floor(value) || std::abs(value) > 1e9) {
    Fail(key, "expected an integer, got " + node.Scalar());
  }
  return static_cast<int>(value);
}

int YamlReader::PositiveIntegerOr(const YAML::Node& map, const std::string& path,
                                  const std::string& key, int fallback) const {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) return fallback;
  const int value = Integer(node, Join(path, key));
  if (value < 1) Fail(Join(path, key), "must be >= 1, got " + std::to_string(value));
  return value;
}

bool YamlReader::Bool(const YAML::Node& node, const std::string& key) const {
  bool value;
  if (!node.IsScalar() || !YAML::convert<bool>::decode(node, value)) {
    Fail(key, "expected true or false, got " + DescribeYaml(node));
  }
  return value;
}

std::string YamlReader::String(const YAML::Node& map, const std::string& path,
                               const std::string& key) const {
  const YAML::Node node = Required(map, path, key);
  if (!node.IsScalar()) Fail(Join(path, key), "expected a string, got " + DescribeYaml(node));
  return node.Scalar();
}

std::vector<int64_t> YamlSeedList(const YAML::Node& node, const std::string& source,
                                  const std::string& key) {
  bool ok = node.IsSequence() && node.size() > 0;
  std::vector<int64_t> seeds;
  for (size_t i = 0; ok && i < node.size(); ++i) {
    // The one integer rule of this reader (2.0 is 2).
    const std::optional<int64_t> seed = YamlInteger<int64_t>(node[i]);
    ok = seed.has_value() && *seed >= 0 &&
         std::find(seeds.begin(), seeds.end(), *seed) == seeds.end();
    if (ok) seeds.push_back(*seed);
  }
  if (!ok) {
    YAML::Emitter text;
    text << YAML::Flow << node;
    throw ConfigError(source, key,
                      std::string("expected a list of distinct integers >= 0, got ") + text.c_str());
  }
  return seeds;
}

}  // namespace uavnav::core
