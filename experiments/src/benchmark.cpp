#include "uavnav/experiments/benchmark.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <utility>

#include "uavnav/core/atomic_file.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/experiments/bench_shard.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using geometry::ConfigError;

std::string Percent(const nlohmann::ordered_json& x) {
  if (!x.is_number()) return "–";
  char b[32];
  std::snprintf(b, sizeof(b), "%.1f %%", 100.0 * x.get<double>());
  return b;
}

std::string Fixed(const nlohmann::ordered_json& x, int digits) {
  if (!x.is_number()) return "–";
  char b[32];
  std::snprintf(b, sizeof(b), "%.*f", digits, x.get<double>());
  return b;
}

// A rate, with its bootstrap interval across seeds when the method has one: "93.7 % [91.0, 95.9]".
std::string RateCell(const nlohmann::ordered_json& method, const std::string& rate) {
  const std::string mean = Percent(method[rate]);
  const auto ci = method.find(rate + "_ci95");
  if (ci == method.end() || !ci->is_array() || ci->size() != 2) return mean;
  char b[64];
  std::snprintf(b, sizeof(b), " [%.1f, %.1f]", 100.0 * (*ci)[0].get<double>(),
                100.0 * (*ci)[1].get<double>());
  return mean + b;
}

// `seeds: [1, 2, 3]`: distinct non-negative integers.
void ReadSeeds(const std::string& source, const std::string& key, const YAML::Node& node,
               BenchMethod* method) {
  method->seeds = core::YamlSeedList(node, source, key);
}

// `start: [x, y, z]` and `goal: [x, y, z]`: three finite numbers (checked against the scenario
// once every method is read).
void ReadStart(const std::string& source, const std::string& key, const YAML::Node& node,
               BenchMethod* method) {
  method->start = core::YamlReader(source).Vector<3>(node, key);
}
void ReadGoal(const std::string& source, const std::string& key, const YAML::Node& node,
              BenchMethod* method) {
  method->goal = core::YamlReader(source).Vector<3>(node, key);
}

}  // namespace

std::string SeedCheckpoint(const std::string& pattern, int64_t seed) {
  std::string path = pattern;
  const std::string token = "{seed}", value = std::to_string(seed);
  for (size_t at = path.find(token); at != std::string::npos;
       at = path.find(token, at + value.size())) {
    path.replace(at, token.size(), value);
  }
  return path;
}

BenchConfig LoadBenchConfig(const std::string& path) {
  const YAML::Node root = core::LoadYamlMapFile(path);
  struct Top {
    std::string scenario, supervisor;
    int episodes = 2000;
    uint64_t seed = 1000000;
  } top;
  YAML::Node top_node;
  for (const auto& item : root) {
    const std::string key = core::YamlKey(item.first, path, "");
    if (key != "methods") top_node[key] = item.second;
  }
  core::YamlFields<Top>()
      .String("scenario", &Top::scenario)
      .String("supervisor", &Top::supervisor)
      .Int("episodes", &Top::episodes)
      .Integer("seed", &Top::seed)
      .Read(top_node, path, &top);
  const std::string base = fs::path(path).parent_path().string();
  BenchConfig config;
  config.scenario = core::ResolvePath(base, top.scenario);
  config.supervisor_config = core::ResolvePath(base, top.supervisor);
  config.episodes = top.episodes;
  config.seed = top.seed;
  if (config.scenario.empty()) throw ConfigError(path, "scenario", "missing");
  if (config.episodes < 1)
    throw ConfigError(path, "episodes", "must be >= 1, got " + std::to_string(config.episodes));
  const YAML::Node methods = root["methods"];  // an invalid node when absent: test IsDefined first
  if (!methods.IsDefined())
    throw ConfigError(path, "methods", "missing (the list of methods to run)");
  if (!methods.IsSequence() || methods.size() == 0) {
    throw ConfigError(path, "methods",
                      "expected a non-empty list, got " + core::DescribeYaml(methods));
  }
  const auto fields = core::YamlFields<BenchMethod>()
                          .Custom("seeds", ReadSeeds)
                          .Custom("start", ReadStart)
                          .Custom("goal", ReadGoal)
                          .String("name", &BenchMethod::name)
                          .String("controller", &BenchMethod::controller)
                          .String("checkpoint", &BenchMethod::checkpoint)
                          .String("env", &BenchMethod::env)
                          .Bool("supervisor", &BenchMethod::supervisor)
                          .Bool("guided", &BenchMethod::guided)
                          .Int("episodes", &BenchMethod::episodes)
                          .Custom("disturbances", [&base](const std::string& source,
                                                          const std::string& key,
                                                          const YAML::Node& node, BenchMethod* m) {
                            m->disturbances =
                                node.IsScalar()
                                    ? hybrid::LoadDisturbances(core::ResolvePath(base, node.Scalar()))
                                    : hybrid::DisturbancesFromYaml(node, source, key);
                          });
  for (size_t k = 0; k < methods.size(); ++k) {
    const std::string key = "methods[" + std::to_string(k) + "]";
    BenchMethod m;
    fields.Read(methods[k], path, &m, key);
    if (m.name.empty()) throw ConfigError(path, key + ".name", "missing");
    for (const BenchMethod& earlier : config.methods) {
      if (earlier.name == m.name)
        throw ConfigError(path, key + ".name", "duplicate name '" + m.name + "'");
    }
    if (m.controller.empty() == m.checkpoint.empty()) {
      throw ConfigError(path, key, "needs exactly one of controller and checkpoint");
    }
    if (m.env.empty()) throw ConfigError(path, key + ".env", "missing");
    if (m.episodes < 0 || m.episodes > config.episodes) {
      throw ConfigError(path, key + ".episodes",
                        "must be in [1, " + std::to_string(config.episodes) + "] (the first episodes "
                        "of the suite), got " + std::to_string(m.episodes));
    }
    if (!m.controller.empty())
      hybrid::RequireBaselineController(m.controller, path, key + ".controller");
    if (!m.seeds.empty() && !m.controller.empty()) {
      throw ConfigError(path, key + ".seeds",
                        "only for checkpoints (a baseline has no training seed)");
    }
    if (!m.seeds.empty() && m.checkpoint.find("{seed}") == std::string::npos) {
      throw ConfigError(
          path, key + ".checkpoint",
          "with seeds, must hold {seed} (one checkpoint per seed), got '" + m.checkpoint + "'");
    }
    if (m.seeds.empty() && m.checkpoint.find("{seed}") != std::string::npos) {
      throw ConfigError(path, key + ".seeds",
                        "missing: the checkpoint '" + m.checkpoint + "' holds {seed}");
    }
    m.checkpoint = core::ResolvePath(base, m.checkpoint);
    m.env = core::ResolvePath(base, m.env);
    config.methods.push_back(m);
  }
  // A method's own mission, checked as `uavnav eval --start/--goal` checks it.
  std::optional<geometry::Scenario> scenario;
  for (size_t k = 0; k < config.methods.size(); ++k) {
    const BenchMethod& m = config.methods[k];
    if (!m.start && !m.goal) continue;
    if (!scenario) scenario = geometry::Scenario::LoadFile(config.scenario);
    const std::string key = "methods[" + std::to_string(k) + "]";
    scenario->WithMission(m.start, m.goal, path, key + ".start", key + ".goal");
  }
  return config;
}

namespace {
BenchResult RunBenchmarkInto(const BenchConfig& config, const std::string& out_dir, int threads,
                             const std::function<void(const std::string&, int, int)>& progress);
}  // namespace

BenchResult RunBenchmark(const BenchConfig& config, const std::string& out_dir, int threads,
                         const std::function<void(const std::string&, int, int)>& progress) {
  // Refuse an unusable output folder before the episodes, not after them.
  std::error_code ec;
  const bool existed = fs::exists(out_dir, ec);
  fs::create_directories(out_dir, ec);
  if (ec)
    throw ConfigError("command line", "--out", "cannot create '" + out_dir + "': " + ec.message());
  try {
    return RunBenchmarkInto(config, out_dir, threads, progress);
  } catch (...) {
    // Nothing partial is left behind (DESIGN §7): a folder this run created goes again.
    if (!existed) fs::remove_all(out_dir, ec);
    throw;
  }
}

namespace {

BenchResult RunBenchmarkInto(const BenchConfig& config, const std::string& out_dir, int threads,
                             const std::function<void(const std::string&, int, int)>& progress) {
  // The unsharded bench is the one-shard case, so that merged shards equal it by construction.
  const BenchShard whole = RunBenchShard(config, ShardSpec{}, threads, progress);
  BenchResult result = WriteBenchResults(whole, out_dir);
  if (config.record_episodes > 0) {
    Recording recording = MakeRecording(geometry::Scenario::LoadFile(config.scenario),
                                        hybrid::EnvConfig{}, whole.reference_path);
    for (const BenchRun& run : whole.runs) {
      for (const EpisodeRecording& e : run.eval.recordings) {
        recording.episodes.push_back(e);
        recording.episodes.back().method = RunRowName(run);
      }
    }
    fs::create_directories(fs::path(out_dir) / "recordings");
    SaveRecording(recording, (fs::path(out_dir) / "recordings" / "bench.json").string());
  }
  return result;
}

}  // namespace

std::string ResultsTable(const nlohmann::ordered_json& summary) {
  std::ostringstream t;
  t << "| method | success | collision | safety violation | timeout | path / reference | "
       "min clearance p5 (m) | interventions / episode | ms / step |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  const int64_t suite = summary.value("episodes", int64_t{0});
  for (const auto& [name, m] : summary.at("methods").items()) {
    // A method flown on fewer episodes (BenchMethod::episodes) says so.
    const int64_t runs = m.contains("seeds") ? static_cast<int64_t>(m["seeds"].size()) : 1;
    const int64_t flown = m.value("episodes", suite * runs);
    const std::string label = suite == 0 || flown == suite * runs
                                  ? name
                                  : name + " (first " + std::to_string(flown / runs) + ")";
    t << "| " << label << " | " << RateCell(m, "success_rate") << " | "
      << RateCell(m, "collision_rate") << " | " << Percent(m["safety_violation_rate"]) << " | "
      << RateCell(m, "timeout_rate") << " | " << Fixed(m["path_length_ratio"], 3) << " | "
      << Fixed(m["min_clearance"]["p5"], 2) << " | " << Fixed(m["interventions_per_episode"], 2)
      << " | " << Fixed(m["ms_per_step"], 4) << " |\n";
  }
  for (const auto& [name, why] : summary.at("skipped").items()) {
    t << "| " << name << " | skipped: " << why.get<std::string>() << " | | | | | | | |\n";
  }
  return t.str();
}

}  // namespace uavnav::experiments
