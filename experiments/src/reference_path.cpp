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

namespace {

struct Reference {
  double length_m = 0.0;
  planning::Path waypoints;
};

Reference CachedReference(std::shared_ptr<const geometry::Scenario> scenario,
                          const hybrid::EnvConfig& env) {
  // The plan is a deterministic function of the scene and the envelope: every method of a
  // bench (and every seed) flying the same layout reads one plan instead of planning it again.
  const std::string key = geometry::ScenarioToYaml(*scenario) + "|" +
                          core::FormatNumber(env.safety_distance_m) + "|" +
                          core::FormatNumber(env.uav_radius_m) + "|" +
                          (env.min_vertical_speed_mps < 0 ? "descent" : "climb");
  static std::mutex mutex;
  static std::map<std::string, Reference> references;
  {
    std::lock_guard<std::mutex> lock(mutex);
    if (const auto found = references.find(key); found != references.end()) return found->second;
  }
  const planning::PlanResult plan = PlanReferencePath(std::move(scenario), env);
  Reference reference;
  if (plan.solved()) reference = {plan.length_m, plan.waypoints};
  std::lock_guard<std::mutex> lock(mutex);
  if (references.size() >= 4096) references.clear();  // bounded in a long-lived process (Python)
  references.emplace(key, reference);
  return reference;
}

}  // namespace

planning::Path ReferenceWaypoints(std::shared_ptr<const geometry::Scenario> scenario,
                                  const hybrid::EnvConfig& env) {
  return CachedReference(std::move(scenario), env).waypoints;
}

double ReferencePathLength(std::shared_ptr<const geometry::Scenario> scenario,
                           const hybrid::EnvConfig& env) {
  return CachedReference(std::move(scenario), env).length_m;
}

}  // namespace uavnav::experiments
