#include "uavnav/experiments/shard.h"

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "shard_json.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/core/build_info.h"
#include "uavnav/core/demand.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::experiments {
namespace {

using geometry::ConfigError;
using internal::Get;
using Json = nlohmann::ordered_json;

constexpr const char* kEvalShardFormat = "uavnav-eval-shard";
constexpr int kShardVersion = 3;  // 2: episode rows carry start and goal; 3: and difficulty
// Bumped whenever the code changes which episodes a fingerprint stands for, so that a shard of
// older code is neither taken as current (sweep resume) nor merged with newer shards.
//   2: the RRT* tracker's replans end on an iteration budget (not a 0.2 s clock); the
//      supervisor's maneuver limits are the env's (no longer in the supervisor fingerprint).
constexpr int kFingerprintVersion = 2;

Json Number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return x;
}

double GetNumber(const Json& json, const char* name, const std::string& source,
                 const std::string& key) {
  const std::string full = key.empty() ? name : key + "." + name;
  if (!json.is_object() || !json.contains(name)) throw ConfigError(source, full, "missing");
  const Json& v = json.at(name);
  if (v.is_number()) return v.get<double>();
  if (v == "inf") return std::numeric_limits<double>::infinity();
  if (v == "-inf") return -std::numeric_limits<double>::infinity();
  if (v == "nan") return std::numeric_limits<double>::quiet_NaN();
  throw ConfigError(source, full, "expected a number, got " + v.dump());
}

hybrid::Outcome ParseOutcome(const std::string& text, const std::string& source,
                             const std::string& key) {
  // A finished episode's outcome: any name of the table but "running".
  if (hybrid::OutcomeNames().Contains(text) &&
      hybrid::OutcomeNames().Parse(text) != hybrid::Outcome::kRunning) {
    return hybrid::OutcomeNames().Parse(text);
  }
  throw ConfigError(source, key, "expected success, collision or timeout, got '" + text + "'");
}

void Difference(const Json& a, const Json& b, const std::string& key, std::string* out) {
  if (!out->empty() || a == b) return;
  if (a.is_object() && b.is_object()) {
    for (const auto& [name, value] : a.items()) {
      const std::string sub = key.empty() ? name : key + "." + name;
      Difference(value, b.contains(name) ? b.at(name) : Json(), sub, out);
    }
    for (const auto& [name, value] : b.items()) {
      if (!a.contains(name)) Difference(Json(), value, key.empty() ? name : key + "." + name, out);
    }
    return;
  }
  if (a.is_array() && b.is_array() && a.size() == b.size()) {
    for (size_t i = 0; i < a.size(); ++i)
      Difference(a[i], b[i], key + "[" + std::to_string(i) + "]", out);
    return;
  }
  *out = key + ": " + (a.is_null() ? "absent" : a.dump()) + " vs " +
         (b.is_null() ? "absent" : b.dump());
}

}  // namespace

std::string Sha256Hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1) {
    throw std::runtime_error("OpenSSL EVP_Digest(sha256) failed");
  }
  std::string hex;
  char two[3];
  for (unsigned int i = 0; i < size; ++i) {
    std::snprintf(two, sizeof(two), "%02x", digest[i]);
    hex += two;
  }
  return hex;
}

std::string FileSha256(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, "", "cannot read file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return Sha256Hex(bytes.str());
}

int ShardSpec::begin(int total) const {
  return static_cast<int>(static_cast<int64_t>(index) * total / count);
}

int ShardSpec::end(int total) const {
  return static_cast<int>(static_cast<int64_t>(index + 1) * total / count);
}

std::string ShardSpec::ToString() const {
  return std::to_string(index) + "/" + std::to_string(count);
}

ShardSpec ParseShardSpec(const std::string& flag, const std::string& text) {
  ShardSpec spec;
  int used = 0;
  if (std::sscanf(text.c_str(), "%d/%d%n", &spec.index, &spec.count, &used) != 2 ||
      used != static_cast<int>(text.size()) || spec.count < 1 || spec.index < 0 ||
      spec.index >= spec.count) {
    throw ConfigError("command line", flag, "expected K/N with 0 <= K < N, got '" + text + "'");
  }
  return spec;
}

Json EpisodeToJson(const hybrid::EpisodeInfo& e) {
  Json j;
  j["seed"] = e.seed;
  j["layout_index"] = e.layout_index;
  j["reference_path_length"] = Number(e.reference_path_length_m);
  j["outcome"] = ToString(e.outcome);
  j["steps"] = e.steps;
  j["return"] = Number(e.episode_return);
  j["path_length"] = Number(e.path_length_m);
  j["time"] = Number(e.time_s);
  j["min_clearance"] = Number(e.min_clearance_m);
  j["safety_violated"] = e.safety_violated;
  j["safety_violation_steps"] = e.safety_violation_steps;
  j["interventions"] = e.supervisor_interventions;
  j["supervised_steps"] = e.supervised_steps;
  j["final_position"] = {Number(e.final_position[0]), Number(e.final_position[1]),
                         Number(e.final_position[2])};
  j["final_goal_distance"] = Number(e.final_goal_distance_m);
  j["start"] = {Number(e.start[0]), Number(e.start[1]), Number(e.start[2])};
  j["goal"] = {Number(e.goal[0]), Number(e.goal[1]), Number(e.goal[2])};
  return j;
}

hybrid::EpisodeInfo EpisodeFromJson(const Json& j, const std::string& source,
                                    const std::string& key) {
  hybrid::EpisodeInfo e;
  e.seed = Get<uint64_t>(j, "seed", source, key);
  e.layout_index = Get<uint64_t>(j, "layout_index", source, key);
  e.reference_path_length_m = GetNumber(j, "reference_path_length", source, key);
  e.outcome = ParseOutcome(Get<std::string>(j, "outcome", source, key), source, key + ".outcome");
  e.steps = Get<int>(j, "steps", source, key);
  e.episode_return = GetNumber(j, "return", source, key);
  e.path_length_m = GetNumber(j, "path_length", source, key);
  e.time_s = GetNumber(j, "time", source, key);
  e.min_clearance_m = GetNumber(j, "min_clearance", source, key);
  e.safety_violated = Get<bool>(j, "safety_violated", source, key);
  e.safety_violation_steps = Get<int>(j, "safety_violation_steps", source, key);
  e.supervisor_interventions = Get<int>(j, "interventions", source, key);
  e.supervised_steps = Get<int>(j, "supervised_steps", source, key);
  const auto point = [&](const char* name, double* out) {
    const Json p = Get<Json>(j, name, source, key);
    if (!p.is_array() || p.size() != 3) {
      throw ConfigError(source, key + "." + name, "expected 3 numbers");
    }
    for (int i = 0; i < 3; ++i) out[i] = GetNumber(Json{{"x", p[i]}}, "x", source, key + "." + name);
  };
  point("final_position", e.final_position);
  e.final_goal_distance_m = GetNumber(j, "final_goal_distance", source, key);
  point("start", e.start);
  point("goal", e.goal);
  return e;
}

Json DifficultyToJson(const geometry::EpisodeDifficulty& d) {
  Json j;
  j["straight_line"] = Number(d.straight_line_m);
  j["obstacles_per_100m"] = Number(d.obstacles_per_100m);
  j["reference_over_straight"] = Number(d.reference_over_straight);
  j["blocked_fraction"] = Number(d.blocked_fraction);
  j["speed_over_uav"] = Number(d.speed_over_uav);
  return j;
}

geometry::EpisodeDifficulty DifficultyFromJson(const Json& j, const std::string& source,
                                               const std::string& key) {
  geometry::EpisodeDifficulty d;
  d.straight_line_m = GetNumber(j, "straight_line", source, key);
  d.obstacles_per_100m = GetNumber(j, "obstacles_per_100m", source, key);
  d.reference_over_straight = GetNumber(j, "reference_over_straight", source, key);
  d.blocked_fraction = GetNumber(j, "blocked_fraction", source, key);
  d.speed_over_uav = GetNumber(j, "speed_over_uav", source, key);
  return d;
}

Json SupervisorStatsToJson(const hybrid::SupervisorStats& s) {
  Json j;
  j["episodes"] = s.episodes;
  j["steps"] = s.steps;
  j["interventions"] = s.interventions;
  j["supervised_steps"] = s.supervised_steps;
  j["maneuver_steps"] = s.maneuver_steps;
  j["trigger_steps"] = s.trigger_steps;
  j["fallbacks"] = s.fallbacks;
  j["min_clearance"] = Number(s.min_clearance_m);
  return j;
}

hybrid::SupervisorStats SupervisorStatsFromJson(const Json& j, const std::string& source,
                                                const std::string& key) {
  hybrid::SupervisorStats s;
  s.episodes = Get<int>(j, "episodes", source, key);
  s.steps = Get<int>(j, "steps", source, key);
  s.interventions = Get<int>(j, "interventions", source, key);
  s.supervised_steps = Get<int>(j, "supervised_steps", source, key);
  s.maneuver_steps = Get<decltype(s.maneuver_steps)>(j, "maneuver_steps", source, key);
  s.trigger_steps = Get<decltype(s.trigger_steps)>(j, "trigger_steps", source, key);
  s.fallbacks = Get<int>(j, "fallbacks", source, key);
  s.min_clearance_m = GetNumber(j, "min_clearance", source, key);
  return s;
}

std::string FingerprintDifference(const Json& a, const Json& b) {
  std::string out;
  Difference(a, b, "", &out);
  return out;
}

Json EvalFingerprint(const std::string& scenario_path, const hybrid::EnvConfig& env,
                     const std::string& controller, const std::string& checkpoint,
                     const EvaluationConfig& config) {
  Json f;
  f["fingerprint_version"] = kFingerprintVersion;
  f["scenario_sha256"] = FileSha256(scenario_path);
  Json env_json = Json::object();
  for (const auto& [key, value] : hybrid::FieldValues(env)) env_json[key] = value;
  f["env"] = env_json;
  if (checkpoint.empty()) {
    f["controller"] = controller;
  } else {
    f["checkpoint_sha256"] = FileSha256(checkpoint);
  }
  if (config.supervisor) {
    Json supervisor = Json::object();
    for (const auto& [key, value] : hybrid::FieldValues(config.supervisor_config))
      supervisor[key] = value;
    f["supervisor"] = supervisor;
  } else {
    f["supervisor"] = nullptr;
  }
  f["seed"] = config.seed;
  f["episodes"] = config.episodes;
  f["reference_path_length"] = Number(config.reference_path_length_m);
  f["reference_per_layout"] = config.reference_per_layout;
  return f;
}

void AddMissionFingerprint(const std::optional<Eigen::Vector3d>& start,
                           const std::optional<Eigen::Vector3d>& goal, Json* fingerprint) {
  if (!start && !goal) return;
  const auto point = [](const std::optional<Eigen::Vector3d>& p) {
    return p ? Json{p->x(), p->y(), p->z()} : Json(nullptr);
  };
  (*fingerprint)["mission"] = {{"start", point(start)}, {"goal", point(goal)}};
}

EvalShard EvaluateShard(std::shared_ptr<const geometry::Scenario> scenario,
                        const hybrid::EnvConfig& env_config, const hybrid::Controller& controller,
                        const EvaluationConfig& config, const ShardSpec& shard, Json fingerprint,
                        const std::string& method, const ProgressCallback& progress) {
  config.Validate();
  EvalShard out;
  out.fingerprint = std::move(fingerprint);
  out.shard = shard;
  out.total_episodes = config.episodes;
  out.seed = config.seed;
  out.method = method;
  out.scenario_name = scenario->name();
  out.supervisor = config.supervisor;
  out.reference_path_length_m = config.reference_path_length_m;
  out.reference_per_layout = config.reference_per_layout;
  const int begin = shard.begin(config.episodes), end = shard.end(config.episodes);
  if (end == begin) return out;  // more shards than episodes: an empty share
  EvaluationConfig part = config;
  part.seed = config.seed + static_cast<uint64_t>(begin);
  part.episodes = end - begin;
  const EvaluationResult r = Evaluate(std::move(scenario), env_config, controller, part, progress);
  out.episodes = r.episodes;
  out.difficulty = r.difficulty;
  out.supervisor_stats = r.supervisor;
  out.recordings = r.recordings;
  long long steps = 0;
  for (const hybrid::EpisodeInfo& e : r.episodes) steps += e.steps;
  out.seconds = std::isfinite(r.metrics.ms_per_step) ? r.metrics.ms_per_step * steps / 1e3 : 0.0;
  return out;
}

namespace internal {

Json ShardHeaderToJson(const ShardHeader& header, const char* format, int version) {
  Json j;
  j["format"] = format;
  j["version"] = version;
  j["shard"] = header.shard.index;
  j["shards"] = header.shard.count;
  j["fingerprint"] = header.fingerprint;
  j["episodes_total"] = header.total_episodes;
  j["seed"] = header.seed;
  j["uavnav_version"] = core::VersionString();  // informative: readers do not need it
  return j;
}

void ReadShardHeader(const Json& j, const char* format, int version, const std::string& written_by,
                     const std::string& source, const std::string& prefix, ShardHeader* header) {
  const std::string dot = prefix.empty() ? "" : prefix + ".";
  if (!j.is_object() || j.value("format", "") != format) {
    throw ConfigError(source, dot + "format",
                      std::string("expected ") + format + " (" + written_by + ")");
  }
  if (Get<int>(j, "version", source, prefix) != version) {
    throw ConfigError(source, dot + "version",
                      "expected " + std::to_string(version) + ", got " + j["version"].dump());
  }
  ShardSpec& shard = header->shard;
  shard.index = Get<int>(j, "shard", source, prefix);
  shard.count = Get<int>(j, "shards", source, prefix);
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count) {
    throw ConfigError(source, dot + "shard",
                      "expected 0 <= shard < shards, got " + shard.ToString());
  }
  header->fingerprint = Get<Json>(j, "fingerprint", source, prefix);
  header->total_episodes = Get<int>(j, "episodes_total", source, prefix);
  header->seed = Get<uint64_t>(j, "seed", source, prefix);
}

}  // namespace internal

Json EvalShardToJson(const EvalShard& s) {
  Json j = internal::ShardHeaderToJson(s, kEvalShardFormat, kShardVersion);
  j["method"] = s.method;
  j["scenario"] = s.scenario_name;
  j["supervisor"] = s.supervisor;
  j["reference_path_length"] = Number(s.reference_path_length_m);
  j["reference_per_layout"] = s.reference_per_layout;
  j["seconds"] = s.seconds;
  j["supervisor_stats"] = SupervisorStatsToJson(s.supervisor_stats);
  UAVNAV_DEMAND(s.difficulty.size() == s.episodes.size(),
                "a shard's difficulty rows must match its episodes");
  Json rows = Json::array();
  for (size_t i = 0; i < s.episodes.size(); ++i) {
    Json row = EpisodeToJson(s.episodes[i]);
    row["difficulty"] = DifficultyToJson(s.difficulty[i]);
    rows.push_back(std::move(row));
  }
  j["episodes"] = rows;
  return j;
}

EvalShard EvalShardFromJson(const Json& j, const std::string& path, const std::string& prefix) {
  const std::string dot = prefix.empty() ? "" : prefix + ".";
  EvalShard s;
  internal::ReadShardHeader(j, kEvalShardFormat, kShardVersion,
                            "a file of uavnav eval --shard K/N --out F", path, prefix, &s);
  s.method = Get<std::string>(j, "method", path, prefix);
  s.scenario_name = Get<std::string>(j, "scenario", path, prefix);
  s.supervisor = Get<bool>(j, "supervisor", path, prefix);
  s.reference_path_length_m = GetNumber(j, "reference_path_length", path, prefix);
  s.reference_per_layout = Get<bool>(j, "reference_per_layout", path, prefix);
  s.seconds = GetNumber(j, "seconds", path, prefix);
  s.supervisor_stats = SupervisorStatsFromJson(Get<Json>(j, "supervisor_stats", path, prefix), path,
                                               dot + "supervisor_stats");
  const Json rows = Get<Json>(j, "episodes", path, prefix);
  const int begin = s.shard.begin(s.total_episodes), end = s.shard.end(s.total_episodes);
  if (!rows.is_array() || static_cast<int>(rows.size()) != end - begin) {
    throw ConfigError(path, dot + "episodes",
                      "expected " + std::to_string(end - begin) + " rows for shard " +
                          s.shard.ToString() + " of " + std::to_string(s.total_episodes) +
                          " episodes");
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::string key = dot + "episodes[" + std::to_string(i) + "]";
    s.episodes.push_back(EpisodeFromJson(rows[i], path, key));
    s.difficulty.push_back(
        DifficultyFromJson(Get<Json>(rows[i], "difficulty", path, key), path, key + ".difficulty"));
    if (s.episodes.back().seed != s.seed + begin + i) {
      throw ConfigError(path, key + ".seed",
                        "expected " + std::to_string(s.seed + begin + i) + ", got " +
                            std::to_string(s.episodes.back().seed));
    }
  }
  return s;
}

Json ReadJsonFile(const std::string& path, const std::string& what) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path, "", "cannot read the " + what);
  try {
    return Json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw ConfigError(path, "", "not a " + what + " (JSON error: " + e.what() + ")");
  }
}

void WriteEvalShard(const EvalShard& s, const std::string& path) {
  core::WriteFileAtomically(path, EvalShardToJson(s).dump(1) + "\n");
}

EvalShard ReadEvalShard(const std::string& path) {
  return EvalShardFromJson(ReadJsonFile(path, "shard file"), path, "");
}

std::vector<int> CompleteShardSet(const std::vector<ShardSpec>& specs,
                                  const std::vector<const Json*>& fingerprints,
                                  const std::vector<std::string>& paths) {
  if (specs.empty()) throw ConfigError("command line", "shards", "no shards given");
  const int count = specs[0].count;
  std::vector<int> owner(count, -1);
  for (size_t i = 0; i < specs.size(); ++i) {
    if (specs[i].count != count) {
      throw ConfigError(paths[i], "shards",
                        "shard " + specs[i].ToString() + " does not belong to the set of " +
                            std::to_string(count) + " of " + paths[0]);
    }
    const std::string difference = FingerprintDifference(*fingerprints[0], *fingerprints[i]);
    if (!difference.empty()) {
      throw ConfigError(paths[i], "fingerprint",
                        "differs from " + paths[0] + "'s (fingerprint." + difference +
                            "): not shards of the same run");
    }
    if (owner[specs[i].index] >= 0) {
      throw ConfigError(paths[i], "shard",
                        "duplicate shard " + specs[i].ToString() + " (also in " +
                            paths[owner[specs[i].index]] + ")");
    }
    owner[specs[i].index] = static_cast<int>(i);
  }
  for (int k = 0; k < count; ++k) {
    if (owner[k] < 0) {
      throw ConfigError("command line", "shards",
                        "missing shard " + std::to_string(k) + "/" + std::to_string(count) +
                            " of the set of " + paths[0]);
    }
  }
  return owner;
}

EvalShard MergeEvalShards(const std::vector<EvalShard>& shards,
                          const std::vector<std::string>& paths) {
  std::vector<ShardSpec> specs;
  std::vector<const Json*> fingerprints;
  for (const EvalShard& s : shards)
    specs.push_back(s.shard), fingerprints.push_back(&s.fingerprint);
  const std::vector<int> owner = CompleteShardSet(specs, fingerprints, paths);
  EvalShard whole = shards[owner[0]];
  whole.shard = ShardSpec{};
  whole.episodes.clear();
  whole.difficulty.clear();
  whole.supervisor_stats = hybrid::SupervisorStats{};
  whole.seconds = 0;
  for (int k : owner) {
    const EvalShard& s = shards[k];
    whole.episodes.insert(whole.episodes.end(), s.episodes.begin(), s.episodes.end());
    whole.difficulty.insert(whole.difficulty.end(), s.difficulty.begin(), s.difficulty.end());
    whole.supervisor_stats.Merge(s.supervisor_stats);
    whole.seconds += s.seconds;
  }
  return whole;
}

EvaluationResult ToEvaluationResult(const EvalShard& run) {
  EvaluationResult r;
  r.episodes = run.episodes;
  r.difficulty = run.difficulty;
  r.supervisor = run.supervisor_stats;
  long long steps = 0;
  for (const hybrid::EpisodeInfo& e : run.episodes) steps += e.steps;
  r.metrics = ComputeMetrics(
      r.episodes, run.reference_path_length_m,
      steps > 0 ? 1e3 * run.seconds / steps : std::numeric_limits<double>::quiet_NaN());
  return r;
}

}  // namespace uavnav::experiments
