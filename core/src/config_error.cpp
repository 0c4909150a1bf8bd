#include "uavnav/core/config_error.h"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace uavnav::core {

ConfigError::ConfigError(const std::string& source, const std::string& key,
                         const std::string& detail)
    : std::invalid_argument(
          EscapeControlCharacters(source + ": " + (key.empty() ? "" : key + ": ") + detail)),
      source_(source),
      key_(key),
      detail_(detail) {}

ConfigError ConfigError::Within(const std::string& source, const std::string& key_prefix) const {
  return ConfigError(source, key_prefix.empty() ? key_ : JoinKey(key_prefix, key_), detail_);
}

std::string EscapeControlCharacters(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char hex[8];
      std::snprintf(hex, sizeof(hex), "\\x%02x", u);
      out += hex;
    } else {
      out += c;
    }
  }
  return out;
}

std::string JoinKey(const std::string& path, const std::string& key) {
  if (path.empty()) return key;
  if (key.empty()) return path;
  return key[0] == '[' ? path + key : path + "." + key;
}

std::string IndexKey(const std::string& path, size_t index) {
  return path + "[" + std::to_string(index) + "]";
}

std::string FormatNumber(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

std::string FormatDoubleExact(double value) {
  char text[40];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(text, sizeof(text), "%.*g", digits, value);
    if (std::strtod(text, nullptr) == value) break;
  }
  return text;
}

}  // namespace uavnav::core
