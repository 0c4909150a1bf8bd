#include "uavnav/experiments/eval_run.h"

#include <algorithm>
#include <memory>

#include "uavnav/core/atomic_file.h"
#include "uavnav/core/config_error.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/episode_csv.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/experiments/reference_path.h"
#include "uavnav/hybrid/guided_controller.h"
#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/policy_controller.h"

namespace uavnav::experiments {
namespace {

// How MakeEvalRequest's errors name an option: a flag of `uavnav eval` ("--episodes-csv" of
// "command line") or, for a function, its argument ("episodes_csv" of "evaluate").
class OptionNames {
 public:
  explicit OptionNames(const std::string& function) : function_(function) {}

  std::string operator()(const std::string& option) const {
    if (!function_.empty()) return option;
    std::string flag = "--" + option;
    std::replace(flag.begin(), flag.end(), '_', '-');
    return flag;
  }

  // An error of `option` ("" for one of a function's call as a whole).
  core::ConfigError Error(const std::string& option, const std::string& detail) const {
    return core::ConfigError(function_.empty() ? "command line" : function_,
                             option.empty() ? "" : (*this)(option), detail);
  }

  // Refuses an output file whose folder does not exist.
  void RequireFolder(const std::string& option, const std::string& path) const {
    if (!path.empty())
      core::RequireFolderFor(path, function_.empty() ? "command line" : function_, (*this)(option));
  }

  bool is_function() const { return !function_.empty(); }

 private:
  std::string function_;
};

}  // namespace

EvalRequest MakeEvalRequest(const EvalOptions& options, const std::string& function) {
  const OptionNames name(function);
  if (options.controller.empty() == options.checkpoint.empty()) {
    throw name.Error(name.is_function() ? "" : "controller",
                     "give exactly one of " + name("controller") + " and " + name("checkpoint"));
  }
  ShardSpec shard;
  if (!options.shard.empty()) {
    try {
      shard = ParseShardSpec(name("shard"), options.shard);
    } catch (const core::ConfigError& e) {
      throw name.Error("shard", e.detail());
    }
    if (options.out.empty()) {
      throw name.Error("shard", "needs " + name("out") + " SHARD.json to write the shard to");
    }
  }
  if (shard.count > 1 && !options.episodes_csv.empty()) {
    throw name.Error("episodes_csv",
                     "not with " + name("shard") + ": uavnav merge writes the whole CSV");
  }
  if (shard.count > 1 && !options.record.empty()) {
    throw name.Error("record", "not with " + name("shard") + " (record an unsharded eval)");
  }
  if (options.env_given && options.env.empty()) {
    throw name.Error("env", "expected an env config file, got ''");
  }
  // Refuse an unwritable output before the evaluation, not after it.
  name.RequireFolder("episodes_csv", options.episodes_csv);
  name.RequireFolder("out", options.out);
  if (options.record_episodes < 1) {
    throw name.Error("record_episodes",
                     "must be >= 1, got " + std::to_string(options.record_episodes));
  }
  if (options.record_episodes_given && options.record.empty()) {
    throw name.Error("record_episodes", "needs " + name("record") + " FILE");
  }
  name.RequireFolder("record", options.record);

  EvalRequest request;
  request.controller = options.controller;
  request.checkpoint = options.checkpoint;
  request.scenario = options.scenario;
  request.env = options.env;
  request.env_given = options.env_given;
  request.guided = options.guided;
  request.start = options.start;
  request.goal = options.goal;
  request.disturbances = options.disturbances;
  request.supervisor_config = options.supervisor_config;
  request.evaluation.episodes = options.episodes;
  request.evaluation.seed = options.seed;
  request.evaluation.threads = options.threads;
  request.evaluation.supervisor = options.supervisor;
  if (!options.record.empty()) {
    request.evaluation.record_episodes = std::min(options.record_episodes, options.episodes);
  }
  request.reference = options.reference;
  request.shard = shard;
  request.out = options.out;
  request.episodes_csv = options.episodes_csv;
  request.record = options.record;
  return request;
}

std::string MethodName(const hybrid::EnvConfig& env, const hybrid::Controller& flyer,
                       bool supervisor) {
  // A guided flyer is named after the controller it guides: navigator_guided/sac.
  const auto* guided = dynamic_cast<const hybrid::GuidedController*>(&flyer);
  const hybrid::Controller& inner = guided ? guided->inner() : flyer;
  std::string family = hybrid::ToString(env.profile), algorithm = inner.name();
  if (const auto* policy = dynamic_cast<const hybrid::PolicyController*>(&inner)) {
    const auto it = policy->metadata().find("train.name");
    const size_t cut = it == policy->metadata().end() ? std::string::npos : it->second.rfind('_');
    if (cut != std::string::npos && cut > 0 && cut + 1 < it->second.size()) {
      family = it->second.substr(0, cut);
      algorithm = it->second.substr(cut + 1);
    }
  }
  const std::string name = family + (guided ? "_guided" : "") + "/" + algorithm;
  return supervisor ? name + "+supervisor" : name;
}

EvalRun RunEval(const EvalRequest& request, const std::function<void(int, int)>& progress) {
  auto scenario =
      std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(request.scenario));
  if (request.start || request.goal) {
    scenario = std::make_shared<const geometry::Scenario>(
        scenario->WithMission(request.start, request.goal));
  }
  // No file: the built-in configs/env/hybrid.yaml, so that eval runs from any folder.
  hybrid::EnvConfig env =
      request.env.empty() ? hybrid::BuiltInHybridEnvConfig() : hybrid::LoadEnvConfig(request.env);
  // A checkpoint's env settings apply unless the env file was chosen.
  const std::unique_ptr<hybrid::Controller> flyer = hybrid::MakeController(
      request.controller, request.checkpoint, scenario, &env, !request.env_given, request.guided);
  if (!request.disturbances.empty()) {
    env.disturbances = hybrid::LoadDisturbances(request.disturbances);
  }
  EvaluationConfig config = request.evaluation;
  if (config.supervisor && !request.supervisor_config.empty()) {
    config.supervisor_config = hybrid::LoadSupervisorConfig(request.supervisor_config);
  }
  config.Validate();
  // A generator scenario has one reference per layout (planned as its layouts are flown).
  planning::Path reference_path;
  if (request.reference && scenario->has_layout()) {
    config.reference_per_layout = true;
  } else if (request.reference) {
    const planning::PlanResult plan = PlanReferencePath(scenario, env);
    if (plan.solved()) reference_path = plan.waypoints;
    config.reference_path_length_m = plan.solved() ? plan.length_m : 0.0;
  }

  EvalRun out;
  out.name = MethodName(env, *flyer, config.supervisor);
  nlohmann::ordered_json fingerprint;
  if (!request.out.empty()) {
    fingerprint =
        EvalFingerprint(request.scenario, env, request.controller, request.checkpoint, config);
    AddMissionFingerprint(request.start, request.goal, &fingerprint);
    if (request.guided) fingerprint["guided"] = true;
  }
  out.shard =
      EvaluateShard(scenario, env, *flyer, config, request.shard, fingerprint, out.name, progress);
  if (!request.out.empty()) WriteEvalShard(out.shard, request.out);
  if (request.shard.count > 1) return out;
  out.result = ToEvaluationResult(out.shard);
  if (!request.episodes_csv.empty()) WriteEpisodesCsv(request.episodes_csv, out.name, out.result);
  if (!request.record.empty()) {
    Recording recording = MakeRecording(*scenario, env, reference_path);
    for (const EpisodeRecording& e : out.shard.recordings) {
      recording.episodes.push_back(e);
      recording.episodes.back().method = out.name;
    }
    SaveRecording(recording, request.record);
  }
  return out;
}

nlohmann::ordered_json EvalSummaryJson(const EvalShard& run, const EvaluationResult& result) {
  nlohmann::ordered_json out;
  out["method"] = run.method;
  out["scenario"] = run.scenario_name;
  out["seed"] = run.seed;
  out["reference_path_length"] = run.reference_path_length_m > 0
                                     ? nlohmann::ordered_json(run.reference_path_length_m)
                                     : nlohmann::ordered_json(nullptr);
  if (run.reference_per_layout) out["reference"] = "per_layout";
  out["metrics"] = ToJson(result.metrics);
  if (run.supervisor) out["supervisor"] = ToJson(result.supervisor);
  return out;
}

void WriteEpisodesCsv(const std::string& path, const std::string& method,
                      const EvaluationResult& result) {
  std::string csv = EpisodeCsvHeader();
  for (size_t i = 0; i < result.episodes.size(); ++i)
    csv += EpisodeCsvRow(method, result.episodes[i], result.difficulty.at(i));
  core::WriteFileAtomically(path, csv);
}

}  // namespace uavnav::experiments
