#include "uavnav/experiments/reference_path.h"

#include <map>
#include <mutex>
#include <string>
#include <utility>

#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/layout.h"

namespace uavnav::experiments {

planning::PlanResult PlanReferencePath(std::shared_ptr<const geometry::Scenario> scenario,
                                       const hybrid::EnvConfig& env) {
  // Repeatable (an iteration budget, not the clock), in the UAV's vertical envelope (climbing
  // only where the env cannot descend).
  planning::PlannerConfig pc;
  pc.planner = planning::PlannerType::kRrtStar;
  pc.time_limit_s = 10.0;
  pc.max_iterations = 4000;
  pc.safety_distance_m = env.safety_distance_m;
  pc.uav_radius_m = env.uav_radius_m;
  pc.monotone_altitude = !(env.min_vertical_speed_mps < 0);
  return planning::ReferencePlanner(scenario, pc).Plan();
}

double ReferencePathLength(std::shared_ptr<const geometry::Scenario> scenario,
                           const hybrid::EnvConfig& env) {
  // The plan is a deterministic function of the scene and the envelope: every method of a
  // bench (and every seed) flying the same layout reads one plan instead of planning it again.
  const std::string key = geometry::ScenarioToYaml(*scenario) + "|" +
                          core::FormatNumber(env.safety_distance_m) + "|" +
                          core::FormatNumber(env.uav_radius_m) + "|" +
                          (env.min_vertical_speed_mps < 0 ? "descent" : "climb");
  static std::mutex mutex;
  static std::map<std::string, double> lengths;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto found = lengths.find(key); found != lengths.end()) return found->second;
  }
  const planning::PlanResult plan = PlanReferencePath(std::move(scenario), env);
  const double length = plan.solved() ? plan.length_m : 0.0;
  std::lock_guard<std::mutex> lock(mutex);
  if (lengths.size() >= 4096) lengths.clear();  // bounded in a long-lived process (Python)
  lengths.emplace(key, length);
  return length;
}

}  // namespace uavnav::experiments
