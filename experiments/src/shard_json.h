#pragma once
// Internal: what the shard files of eval (shard.cpp) and bench (bench_shard.cpp) read and write
// alike: their common header and the typed read of a key. Not installed.

#include <nlohmann/json.hpp>
#include <string>

#include "uavnav/core/config_error.h"
#include "uavnav/experiments/shard.h"

namespace uavnav::experiments::internal {

/**
 * Key `name` of `json` (an object) as T.
 * @throws core::ConfigError(source, "<key>.<name>", ...) when it is missing or of another type.
 */
template <typename T>
T Get(const nlohmann::ordered_json& json, const std::string& name, const std::string& source,
      const std::string& key) {
  const std::string full = key.empty() ? name : key + "." + name;
  if (!json.is_object() || !json.contains(name)) throw core::ConfigError(source, full, "missing");
  try {
    return json.at(name).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw core::ConfigError(source, full, "wrong type, got " + json.at(name).dump());
  }
}

/**
 * A shard file's first keys: format, version, shard, shards, fingerprint, episodes_total,
 * seed (in this order; the file's own keys follow).
 */
nlohmann::ordered_json ShardHeaderToJson(const ShardHeader& header, const char* format,
                                         int version);

/**
 * Reads the keys ShardHeaderToJson writes (under `prefix`) into `header`.
 * @throws core::ConfigError(source, ...) for another format ("expected <format>
 *   (<written_by>)"), another version, 0 <= shard < shards broken, or a missing or mistyped key.
 */
void ReadShardHeader(const nlohmann::ordered_json& json, const char* format, int version,
                     const std::string& written_by, const std::string& source,
                     const std::string& prefix, ShardHeader* header);

}  // namespace uavnav::experiments::internal
