#pragma once
/**
 * @file
 * The exception for bad input in files, flags and at public API boundaries (STYLE tier 1).
 */

#include <stdexcept>
#include <string>

namespace uavnav::core {

/**
 * Bad input: a config, scenario, checkpoint or recording file, a flag, or an argument at a
 * public API. It keeps its parts — the source (a file name, "command line", a struct name), the
 * key path inside it (`dynamic_obstacles[3].radius`, empty for the whole source) and the detail
 * (what is wrong, with the offending value) — and its message joins them:
 * `paper_test.yaml: dynamic_obstacles[3].radius: must be > 0, got -1`.
 */
class ConfigError : public std::invalid_argument {
 public:
  /**
   * Builds "<source>: <key>: <detail>" on one line (control characters escaped, see
   * EscapeControlCharacters); an empty key is left out. The parts keep the text as given.
   */
  ConfigError(const std::string& source, const std::string& key, const std::string& detail);

  /** The file (or other source) the bad input came from. */
  const std::string& source() const { return source_; }
  /** The key path inside the source, empty when the error concerns the source as a whole. */
  const std::string& key() const { return key_; }
  /** What is wrong, including the offending value. */
  const std::string& detail() const { return detail_; }

  /**
   * The same error, read as part of `source` under `key_prefix`: the one way to prefix a file
   * name (and an outer key path) onto an error met while checking a nested config, e.g.
   * `PlannerConfig: range_m: ...` → `RrtStarTrackerConfig: planner.range_m: ...`.
   */
  ConfigError Within(const std::string& source, const std::string& key_prefix = "") const;

 private:
  std::string source_, key_, detail_;
};

/**
 * `text` with every control character written as a backslash escape (`\n`, `\r`, `\t`,
 * `\x01`), so that a message quoting the input stays one line (DESIGN §7).
 */
std::string EscapeControlCharacters(const std::string& text);

/** `path.key` (or `key` when `path` is empty; `path[3]` when `key` is an index "[3]"). */
std::string JoinKey(const std::string& path, const std::string& key);

/** `path[index]`. */
std::string IndexKey(const std::string& path, size_t index);

/** A number as `operator<<` prints it (6 significant digits), for "got <value>" details. */
std::string FormatNumber(double value);

/** The shortest of %.15g .. %.17g that reads back as the same double. */
std::string FormatDoubleExact(double value);

}  // namespace uavnav::core
