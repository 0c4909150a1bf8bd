#include "uavnav/planning/layout_path_check.h"

#include <memory>

#include "uavnav/geometry/scenario.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::planning {

PlannerConfig LayoutPathCheckPlanner() {
  PlannerConfig config;
  config.planner = PlannerType::kRrtStar;
  config.max_iterations = 20000;
  config.iterations_after_first_solution = 0;
  config.time_limit_s = 30.0;
  config.monotone_altitude = true;  // replaced by the scenario's constraints.descent
  config.simplify = false;
  config.seed = 7;
  return config;
}

geometry::LayoutPathCheck MakeLayoutPathCheck(PlannerConfig config) {
  config.Validate();
  return [config](const std::shared_ptr<const geometry::Scenario>& candidate,
                  const geometry::LayoutConstraints& constraints) {
    PlannerConfig c = config;
    c.safety_distance_m = constraints.safety_distance_m;
    c.uav_radius_m = constraints.uav_radius_m;
    // The scenario's vertical envelope, whatever the method's env (same layouts for every method).
    c.monotone_altitude = !constraints.descent;
    return ReferencePlanner(candidate, c).Plan().solved();
  };
}

}  // namespace uavnav::planning
