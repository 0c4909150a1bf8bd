#include "uavnav/experiments/reference_path.h"

#include <utility>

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
  const planning::PlanResult plan = PlanReferencePath(std::move(scenario), env);
  return plan.solved() ? plan.length_m : 0.0;
}

}  // namespace uavnav::experiments
