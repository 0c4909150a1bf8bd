#include "uavnav/experiments/bench_shard.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>

#include "shard_json.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/core/build_info.h"
#include "uavnav/experiments/episode_csv.h"
#include "uavnav/experiments/reference_path.h"
#include "uavnav/experiments/seed_statistics.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/controller_factory.h"

namespace uavnav::experiments {
namespace {

namespace fs = std::filesystem;
using geometry::ConfigError;
using internal::Get;
using Json = nlohmann::ordered_json;

constexpr const char* kBenchShardFormat = "uavnav-bench-shard";
constexpr int kBenchShardVersion = 3;  // 2: episode rows carry start and goal; 3: and difficulty

Json NumberOrNull(double x) { return std::isfinite(x) ? Json(x) : Json(nullptr); }

std::string ShardFile(const std::string& dir) { return (fs::path(dir) / "shard.json").string(); }

// The --out folder (and its parents), made if missing.
void CreateOutputFolder(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec)
    throw ConfigError("command line", "--out", "cannot create '" + dir + "': " + ec.message());
}

}  // namespace

std::string RunRowName(const BenchRun& run) {
  return run.training_seed < 0 ? run.method
                               : run.method + "@seed" + std::to_string(run.training_seed);
}

namespace {

// A run ready to fly: its controller loaded, env and evaluation settings fixed, fingerprinted.
struct PreparedRun {
  BenchRun run;
  // The scenario this run flies: the bench's, or it with the method's own mission.
  std::shared_ptr<const geometry::Scenario> scenario;
  hybrid::EnvConfig env;
  std::unique_ptr<hybrid::Controller> controller;
  EvaluationConfig evaluation;
};

// Everything of a bench but the episodes: the shard's header, fingerprint and runs.
struct PreparedBench {
  std::shared_ptr<const geometry::Scenario> scenario;
  BenchShard header;
  std::vector<PreparedRun> runs;
};

PreparedBench Prepare(const BenchConfig& config, int threads) {
  PreparedBench p;
  p.scenario =
      std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(config.scenario));
  const hybrid::SupervisorConfig supervisor =
      config.supervisor_config.empty() ? hybrid::SupervisorConfig{}
                                       : hybrid::LoadSupervisorConfig(config.supervisor_config);
  BenchShard& out = p.header;
  out.total_episodes = config.episodes;
  out.seed = config.seed;
  out.scenario_name = p.scenario->name();
  const planning::PlanResult reference = PlanReferencePath(p.scenario, hybrid::EnvConfig{});
  out.reference_path_length_m = reference.solved() ? reference.length_m : 0.0;
  if (reference.solved()) out.reference_path = reference.waypoints;
  Json run_fingerprints = Json::array();
  for (const BenchMethod& m : config.methods) {
    const std::vector<int64_t> seeds = m.seeds.empty() ? std::vector<int64_t>{-1} : m.seeds;
    std::vector<std::string> missing;
    for (int64_t seed : seeds) {
      const std::string path = seed < 0 ? m.checkpoint : SeedCheckpoint(m.checkpoint, seed);
      if (!path.empty() && !fs::exists(path)) missing.push_back(path);
    }
    if (!missing.empty()) {
      std::string files = missing[0];
      if (missing.size() > 1) files += " and " + std::to_string(missing.size() - 1) + " more";
      out.skipped[m.name] = "no checkpoint at " + files + " (train it: see models/README.md)";
      continue;
    }
    // A method's own mission (checked by LoadBenchConfig), with its own reference path.
    const bool mission = m.start || m.goal;
    const auto scenario =
        mission
            ? std::make_shared<const geometry::Scenario>(p.scenario->WithMission(m.start, m.goal))
            : p.scenario;
    for (int64_t seed : seeds) {
      PreparedRun r;
      r.scenario = scenario;
      r.run.method = m.name;
      r.run.training_seed = seed;
      r.run.checkpoint = seed < 0 ? m.checkpoint : SeedCheckpoint(m.checkpoint, seed);
      r.env = hybrid::LoadEnvConfig(m.env);
      r.controller = hybrid::MakeController(m.controller, r.run.checkpoint, scenario, &r.env,
                                            true, m.guided);
      if (m.disturbances) r.env.disturbances = *m.disturbances;
      r.run.profile = ToString(r.env.profile);
      r.run.observation = ToString(r.env.observation);
      // A method's own count is of the suite's first episodes; a smaller suite (bench
      // --episodes) caps it.
      r.evaluation.episodes =
          m.episodes > 0 ? std::min(m.episodes, config.episodes) : config.episodes;
      r.evaluation.seed = config.seed;
      r.evaluation.threads = threads;
      r.evaluation.supervisor = m.supervisor;
      r.evaluation.supervisor_config = supervisor;
      // A method's own mission is measured against its own reference only.
      r.evaluation.reference_path_length_m = mission ? 0.0 : out.reference_path_length_m;
      // Generated suites: each layout's own RRT* reference (planned once per layout); a method's
      // own mission: its scenario's.
      r.evaluation.reference_per_layout = p.scenario->has_layout() || mission;
      r.run.eval.fingerprint =
          EvalFingerprint(config.scenario, r.env, m.controller, r.run.checkpoint, r.evaluation);
      AddMissionFingerprint(m.start, m.goal, &r.run.eval.fingerprint);
      if (m.guided) r.run.eval.fingerprint["guided"] = true;
      run_fingerprints.push_back({{"method", m.name},
                                  {"training_seed", seed < 0 ? Json(nullptr) : Json(seed)},
                                  {"fingerprint", r.run.eval.fingerprint}});
      p.runs.push_back(std::move(r));
    }
  }
  out.fingerprint = {{"scenario_sha256", FileSha256(config.scenario)},
                     {"episodes", config.episodes},
                     {"seed", config.seed},
                     {"runs", run_fingerprints},
                     {"skipped", out.skipped}};
  return p;
}

}  // namespace

nlohmann::ordered_json BenchFingerprint(const BenchConfig& config) {
  return Prepare(config, 1).header.fingerprint;
}

BenchShard RunBenchShard(const BenchConfig& config, const ShardSpec& shard, int threads,
                         const std::function<void(const std::string&, int, int)>& progress) {
  PreparedBench p = Prepare(config, threads);
  BenchShard out = p.header;
  out.shard = shard;
  for (PreparedRun& r : p.runs) {
    const std::string label = RunRowName(r.run);
    // Recordings are of a whole run's first episodes (a shard's first ones are others).
    r.evaluation.record_episodes =
        shard.count == 1 ? std::min(config.record_episodes, r.evaluation.episodes) : 0;
    BenchRun run = r.run;
    run.eval = EvaluateShard(r.scenario, r.env, *r.controller, r.evaluation, shard,
                             r.run.eval.fingerprint, r.run.method, [&](int done, int total) {
                               if (progress) progress(label, done, total);
                             });
    out.runs.push_back(std::move(run));
  }
  return out;
}

void WriteBenchShard(const BenchShard& s, const std::string& dir) {
  CreateOutputFolder(dir);
  Json j = internal::ShardHeaderToJson(s, kBenchShardFormat, kBenchShardVersion);
  j["scenario"] = s.scenario_name;
  j["reference_path_length"] = NumberOrNull(s.reference_path_length_m);
  j["skipped"] = s.skipped;
  Json runs = Json::array();
  for (const BenchRun& r : s.runs) {
    runs.push_back({{"method", r.method},
                    {"training_seed", r.training_seed},
                    {"checkpoint", r.checkpoint},
                    {"profile", r.profile},
                    {"observation", r.observation},
                    {"eval", EvalShardToJson(r.eval)}});
  }
  j["runs"] = runs;
  core::WriteFileAtomically(ShardFile(dir), j.dump(1) + "\n");
}

BenchShard ReadBenchShard(const std::string& dir) {
  const std::string path = ShardFile(dir);
  const Json j =
      ReadJsonFile(path, "bench shard (uavnav bench --shard K/N --out DIR writes DIR/shard.json)");
  BenchShard s;
  internal::ReadShardHeader(j, kBenchShardFormat, kBenchShardVersion,
                            "written by uavnav bench --shard K/N --out DIR", path, "", &s);
  s.scenario_name = Get<std::string>(j, "scenario", path, "");
  const Json reference = Get<Json>(j, "reference_path_length", path, "");
  s.reference_path_length_m = reference.is_number() ? reference.get<double>() : 0.0;
  s.skipped = Get<Json>(j, "skipped", path, "");
  const Json runs = Get<Json>(j, "runs", path, "");
  if (!runs.is_array()) throw ConfigError(path, "runs", "expected a list");
  for (size_t i = 0; i < runs.size(); ++i) {
    const std::string key = "runs[" + std::to_string(i) + "]";
    BenchRun r;
    r.method = Get<std::string>(runs[i], "method", path, key);
    r.training_seed = Get<int64_t>(runs[i], "training_seed", path, key);
    r.checkpoint = Get<std::string>(runs[i], "checkpoint", path, key);
    r.profile = Get<std::string>(runs[i], "profile", path, key);
    r.observation = Get<std::string>(runs[i], "observation", path, key);
    r.eval = EvalShardFromJson(Get<Json>(runs[i], "eval", path, key), path, key + ".eval");
    if (r.eval.shard.index != s.shard.index || r.eval.shard.count != s.shard.count) {
      throw ConfigError(path, key + ".eval.shard",
                        "expected " + s.shard.ToString() + ", got " + r.eval.shard.ToString());
    }
    s.runs.push_back(std::move(r));
  }
  return s;
}

BenchShard MergeBenchShards(const std::vector<BenchShard>& shards,
                            const std::vector<std::string>& dirs) {
  std::vector<ShardSpec> specs;
  std::vector<const Json*> fingerprints;
  std::vector<std::string> files;
  for (size_t i = 0; i < shards.size(); ++i) {
    specs.push_back(shards[i].shard);
    fingerprints.push_back(&shards[i].fingerprint);
    files.push_back(ShardFile(dirs[i]));
  }
  const std::vector<int> owner = CompleteShardSet(specs, fingerprints, files);
  BenchShard whole = shards[owner[0]];
  whole.shard = ShardSpec{};
  for (size_t r = 0; r < whole.runs.size(); ++r) {
    std::vector<EvalShard> parts;
    std::vector<std::string> part_files;
    for (int k : owner) {
      if (shards[k].runs.size() != whole.runs.size()) {
        throw ConfigError(files[k], "runs",
                          "expected " + std::to_string(whole.runs.size()) + " runs, got " +
                              std::to_string(shards[k].runs.size()));
      }
      parts.push_back(shards[k].runs[r].eval);
      part_files.push_back(files[k]);
    }
    whole.runs[r].eval = MergeEvalShards(parts, part_files);
  }
  return whole;
}

BenchResult WriteBenchResults(const BenchShard& whole, const std::string& out_dir) {
  CreateOutputFolder(out_dir);
  Json summary;
  summary["episodes"] = whole.total_episodes;
  summary["seed"] = whole.seed;
  summary["scenario"] = whole.scenario_name;
  summary["reference_path_length"] =
      whole.reference_path_length_m > 0 ? Json(whole.reference_path_length_m) : Json(nullptr);
  summary["uavnav_version"] = core::VersionString();  // the build that wrote this summary
  summary["methods"] = Json::object();
  summary["skipped"] = whole.skipped;
  std::ostringstream episodes_csv;
  episodes_csv << EpisodeCsvHeader();

  // Runs of one method are consecutive (config order, then its seeds).
  for (size_t first = 0; first < whole.runs.size();) {
    size_t last = first;
    while (last < whole.runs.size() && whole.runs[last].method == whole.runs[first].method) ++last;
    std::vector<hybrid::EpisodeInfo> episodes;
    hybrid::SupervisorStats supervisor;
    double seconds = 0;
    long long steps = 0;
    Json seeds = Json::array();
    std::vector<double> rates[3];
    for (size_t r = first; r < last; ++r) {
      const BenchRun& run = whole.runs[r];
      episodes.insert(episodes.end(), run.eval.episodes.begin(), run.eval.episodes.end());
      supervisor.Merge(run.eval.supervisor_stats);
      seconds += run.eval.seconds;
      for (size_t i = 0; i < run.eval.episodes.size(); ++i) {
        steps += run.eval.episodes[i].steps;
        episodes_csv << EpisodeCsvRow(RunRowName(run), run.eval.episodes[i],
                                      run.eval.difficulty.at(i));
      }
      if (run.training_seed >= 0) {
        const Metrics m = ComputeMetrics(run.eval.episodes, 0.0, 0.0);
        seeds.push_back({{"seed", run.training_seed},
                         {"checkpoint", run.checkpoint},
                         {"success_rate", m.success_rate},
                         {"collision_rate", m.collision_rate},
                         {"timeout_rate", m.timeout_rate},
                         {"safety_violation_rate", m.safety_violation_rate}});
        rates[0].push_back(m.success_rate);
        rates[1].push_back(m.collision_rate);
        rates[2].push_back(m.timeout_rate);
      }
    }
    const BenchRun& head = whole.runs[first];
    // The method's own reference (the bench's, or 0 for a method's own mission: its episodes
    // carry theirs).
    const Metrics metrics = ComputeMetrics(
        episodes, head.eval.reference_path_length_m,
        steps > 0 ? 1e3 * seconds / steps : std::numeric_limits<double>::quiet_NaN());
    Json j = ToJson(metrics);
    j["profile"] = head.profile;
    j["observation"] = head.observation;
    if (head.eval.supervisor) j["supervisor"] = ToJson(supervisor);
    if (!seeds.empty()) {
      j["seeds"] = seeds;
      const char* names[3] = {"success_rate", "collision_rate", "timeout_rate"};
      for (int k = 0; k < 3; ++k) {
        const Interval ci = BootstrapMeanInterval(rates[k]);
        j[std::string(names[k]) + "_ci95"] = {ci.low, ci.high};
      }
      if (seeds.size() >= 5) {
        for (int k = 0; k < 3; ++k) j[std::string(names[k]) + "_iqm"] = InterquartileMean(rates[k]);
      }
    }
    summary["methods"][head.method] = j;
    first = last;
  }
  BenchResult result;
  result.summary = summary;
  result.table = ResultsTable(summary);
  core::WriteFileAtomically((fs::path(out_dir) / "summary.json").string(), summary.dump(2) + "\n");
  core::WriteFileAtomically((fs::path(out_dir) / "summary.md").string(), result.table);
  core::WriteFileAtomically((fs::path(out_dir) / "episodes.csv").string(), episodes_csv.str());
  return result;
}

}  // namespace uavnav::experiments
