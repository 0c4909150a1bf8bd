#include "uavnav/ros/route_planning.h"

#include <utility>

namespace uavnav::ros {

planning::PlanResult PlanRoute(std::shared_ptr<const geometry::Scenario> map,
                               const hybrid::EnvConfig& env, const Eigen::Vector3d& start,
                               const Eigen::Vector3d& goal, double time_limit_s) {
  planning::PlannerConfig config;
  config.planner = planning::PlannerType::kRrtStar;
  config.time_limit_s = time_limit_s;
  config.max_iterations = 4000;
  config.safety_distance_m = env.safety_distance_m;
  config.uav_radius_m = env.uav_radius_m;
  config.monotone_altitude = !(env.min_vertical_speed_mps < 0);
  planning::PlanQuery query;
  query.start = start;
  query.goal = goal;
  return planning::ReferencePlanner(std::move(map), config).Plan(query);
}

}  // namespace uavnav::ros
