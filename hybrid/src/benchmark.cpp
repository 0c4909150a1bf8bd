#include "uavnav/hybrid/benchmark.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <utility>

#include "uavnav/geometry/config_error.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/recording.h"
#include "uavnav/planning/reference_planner.h"
#include "yaml_fields.h"

namespace uavnav::hybrid {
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

}  // namespace

void WriteAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << text;
    if (!out) throw ConfigError(path, "", "cannot write");
  }
  fs::rename(tmp, path);
}

planning::PlanResult PlanReferencePath(std::shared_ptr<const geometry::Scenario> scenario,
                                       const EnvConfig& env) {
  // Repeatable (an iteration budget, not the clock), climbing only like the UAV.
  planning::PlannerConfig pc;
  pc.planner = planning::PlannerType::kRrtStar;
  pc.time_limit_s = 10.0;
  pc.max_iterations = 4000;
  pc.safety_distance_m = env.safety_distance;
  pc.uav_radius_m = env.uav_radius;
  pc.monotone_altitude = true;
  return planning::ReferencePlanner(scenario, pc).Plan();
}

double ReferencePathLength(std::shared_ptr<const geometry::Scenario> scenario,
                           const EnvConfig& env) {
  const planning::PlanResult plan = PlanReferencePath(std::move(scenario), env);
  return plan.solved() ? plan.length_m : 0.0;
}

BenchConfig LoadBenchConfig(const std::string& path) {
  const YAML::Node root = internal::LoadYamlMapFile(path);
  struct Top {
    std::string scenario, supervisor;
    int episodes = 2000;
    uint64_t seed = 1000000;
  } top;
  YAML::Node top_node;
  for (const auto& item : root) {
    if (item.first.as<std::string>() != "methods") top_node[item.first.as<std::string>()] = item.second;
  }
  internal::YamlFields<Top>()
      .String("scenario", &Top::scenario)
      .String("supervisor", &Top::supervisor)
      .Int("episodes", &Top::episodes)
      .Integer("seed", &Top::seed)
      .Read(top_node, path, &top);
  const std::string base = fs::path(path).parent_path().string();
  BenchConfig config;
  config.scenario = internal::ResolvePath(base, top.scenario);
  config.supervisor_config = internal::ResolvePath(base, top.supervisor);
  config.episodes = top.episodes;
  config.seed = top.seed;
  if (config.scenario.empty()) throw ConfigError(path, "scenario", "missing");
  if (config.episodes < 1) throw ConfigError(path, "episodes", "must be >= 1, got " + std::to_string(config.episodes));
  const YAML::Node methods = root["methods"];
  if (!methods.IsSequence() || methods.size() == 0) {
    throw ConfigError(path, "methods", "expected a non-empty list, got " + internal::NodeText(methods));
  }
  const auto fields = internal::YamlFields<BenchMethod>()
                          .String("name", &BenchMethod::name)
                          .String("controller", &BenchMethod::controller)
                          .String("checkpoint", &BenchMethod::checkpoint)
                          .String("env", &BenchMethod::env)
                          .Bool("supervisor", &BenchMethod::supervisor);
  for (size_t k = 0; k < methods.size(); ++k) {
    const std::string key = "methods[" + std::to_string(k) + "]";
    BenchMethod m;
    fields.Read(methods[k], path, &m, key);
    if (m.name.empty()) throw ConfigError(path, key + ".name", "missing");
    for (const BenchMethod& earlier : config.methods) {
      if (earlier.name == m.name) throw ConfigError(path, key + ".name", "duplicate name '" + m.name + "'");
    }
    if (m.controller.empty() == m.checkpoint.empty()) {
      throw ConfigError(path, key, "needs exactly one of controller and checkpoint");
    }
    if (m.env.empty()) throw ConfigError(path, key + ".env", "missing");
    m.checkpoint = internal::ResolvePath(base, m.checkpoint);
    m.env = internal::ResolvePath(base, m.env);
    config.methods.push_back(m);
  }
  return config;
}

BenchResult RunBenchmark(const BenchConfig& config, const std::string& out_dir, int threads,
                         const std::function<void(const std::string&, int, int)>& progress) {
  auto scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(config.scenario));
  const SupervisorConfig supervisor =
      config.supervisor_config.empty() ? SupervisorConfig{} : LoadSupervisorConfig(config.supervisor_config);
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec) throw ConfigError("command line", "--out", "cannot create '" + out_dir + "': " + ec.message());

  const planning::PlanResult reference_plan = PlanReferencePath(scenario, EnvConfig{});
  const double reference = reference_plan.solved() ? reference_plan.length_m : 0.0;
  Recording recording;
  if (config.record_episodes > 0) {
    recording = MakeRecording(*scenario, EnvConfig{},
                              reference_plan.solved() ? reference_plan.waypoints : planning::Path{});
  }
  nlohmann::ordered_json summary;
  summary["episodes"] = config.episodes;
  summary["seed"] = config.seed;
  summary["scenario"] = scenario->name();
  summary["reference_path_length"] = reference > 0 ? nlohmann::ordered_json(reference) : nlohmann::ordered_json(nullptr);
  summary["methods"] = nlohmann::ordered_json::object();
  summary["skipped"] = nlohmann::ordered_json::object();
  std::ostringstream episodes_csv;
  episodes_csv << EpisodeCsvHeader();

  for (const BenchMethod& m : config.methods) {
    EnvConfig env = LoadEnvConfig(m.env);
    if (!m.checkpoint.empty() && !fs::exists(m.checkpoint)) {
      summary["skipped"][m.name] = "no checkpoint at " + m.checkpoint + " (train it: see models/README.md)";
      continue;
    }
    const std::unique_ptr<Controller> controller =
        MakeController(m.controller, m.checkpoint, scenario, &env);
    EvaluationConfig ec_config;
    ec_config.episodes = config.episodes;
    ec_config.seed = config.seed;
    ec_config.threads = threads;
    ec_config.supervisor = m.supervisor;
    ec_config.supervisor_config = supervisor;
    ec_config.reference_path_length_m = reference;
    // Generated suites: each layout's own RRT* reference (planned once per layout).
    ec_config.reference_per_layout = scenario->has_layout();
    ec_config.record_episodes = std::min(config.record_episodes, config.episodes);
    const EvaluationResult r = Evaluate(scenario, env, *controller, ec_config,
                                        [&](int done, int total) {
                                          if (progress) progress(m.name, done, total);
                                        });
    nlohmann::ordered_json j = ToJson(r.metrics);
    j["profile"] = ToString(env.profile);
    j["observation"] = ToString(env.observation);
    if (m.supervisor) j["supervisor"] = ToJson(r.supervisor);
    summary["methods"][m.name] = j;
    for (const EpisodeInfo& e : r.episodes) episodes_csv << EpisodeCsvRow(m.name, e);
    for (const EpisodeRecording& e : r.recordings) {
      recording.episodes.push_back(e);
      recording.episodes.back().method = m.name;
    }
  }
  BenchResult result;
  result.summary = summary;
  result.table = ResultsTable(summary);
  WriteAtomically((fs::path(out_dir) / "summary.json").string(), summary.dump(2) + "\n");
  WriteAtomically((fs::path(out_dir) / "summary.md").string(), result.table);
  WriteAtomically((fs::path(out_dir) / "episodes.csv").string(), episodes_csv.str());
  if (config.record_episodes > 0) {
    fs::create_directories(fs::path(out_dir) / "recordings");
    SaveRecording(recording, (fs::path(out_dir) / "recordings" / "bench.json").string());
  }
  return result;
}

std::string ResultsTable(const nlohmann::ordered_json& summary) {
  std::ostringstream t;
  t << "| method | success | collision | safety violation | timeout | path / reference | "
       "min clearance p5 (m) | interventions / episode | ms / step |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [name, m] : summary.at("methods").items()) {
    t << "| " << name << " | " << Percent(m["success_rate"]) << " | " << Percent(m["collision_rate"])
      << " | " << Percent(m["safety_violation_rate"]) << " | " << Percent(m["timeout_rate"]) << " | "
      << Fixed(m["path_length_ratio"], 3) << " | " << Fixed(m["min_clearance"]["p5"], 2) << " | "
      << Fixed(m["interventions_per_episode"], 2) << " | " << Fixed(m["ms_per_step"], 4) << " |\n";
  }
  for (const auto& [name, why] : summary.at("skipped").items()) {
    t << "| " << name << " | skipped: " << why.get<std::string>() << " | | | | | | | |\n";
  }
  return t.str();
}

}  // namespace uavnav::hybrid
