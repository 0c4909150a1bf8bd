#pragma once
/** @file The exception for bad input in files and at public API boundaries. */

#include <cstdio>
#include <stdexcept>
#include <string>

namespace uavnav::geometry {

/**
 * `text` with every control character written as a backslash escape (\n, \t, \x01), so that a
 * message quoting the input stays one line (DESIGN §7).
 */
inline std::string EscapeControlCharacters(const std::string& text) {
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

/**
 * Bad input: a config or scenario file, a flag, or an argument at a public API. The message
 * names the source (file), the key path and the offending value, e.g.
 * `paper_test.yaml: dynamic_obstacles[3].radius: must be > 0, got -1`.
 */
class ConfigError : public std::invalid_argument {
 public:
  /** Builds "<source>: <key>: <what>" on one line (control characters escaped); an empty key is left out. */
  ConfigError(const std::string& source, const std::string& key, const std::string& what)
      : std::invalid_argument(
            EscapeControlCharacters(source + ": " + (key.empty() ? "" : key + ": ") + what)) {}
};

}  // namespace uavnav::geometry
