#include "uavnav/experiments/eval_run.h"

#include <algorithm>
#include <memory>

#include "uavnav/core/atomic_file.h"
#include "uavnav/experiments/benchmark.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/experiments/reference_path.h"
#include "uavnav/hybrid/controller_factory.h"

namespace uavnav::experiments {

EvalRun RunEval(const EvalRequest& request, const std::function<void(int, int)>& progress) {
  auto scenario =
      std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(request.scenario));
  hybrid::EnvConfig env = hybrid::LoadEnvConfig(request.env);
  // A checkpoint's env settings apply unless the env file was chosen.
  const std::unique_ptr<hybrid::Controller> flyer = hybrid::MakeController(
      request.controller, request.checkpoint, scenario, &env, !request.env_given);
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
  out.name = ToString(env.profile) + "/" + flyer->name() + (config.supervisor ? "+supervisor" : "");
  nlohmann::ordered_json fingerprint;
  if (!request.out.empty()) {
    fingerprint =
        EvalFingerprint(request.scenario, env, request.controller, request.checkpoint, config);
  }
  out.shard =
      EvaluateShard(scenario, env, *flyer, config, request.shard, fingerprint, out.name, progress);
  if (!request.out.empty()) WriteEvalShard(out.shard, request.out);
  if (request.shard.count > 1) return out;
  out.result = ToEvaluationResult(out.shard);
  if (!request.episodes_csv.empty())
    WriteEpisodesCsv(request.episodes_csv, out.name, out.result.episodes);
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
                      const std::vector<hybrid::EpisodeInfo>& episodes) {
  std::string csv = hybrid::EpisodeCsvHeader();
  for (const hybrid::EpisodeInfo& e : episodes) csv += hybrid::EpisodeCsvRow(method, e);
  core::WriteFileAtomically(path, csv);
}

}  // namespace uavnav::experiments
