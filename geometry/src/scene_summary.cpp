#include "uavnav/geometry/scene_summary.h"

#include <algorithm>
#include <limits>

#include "uavnav/geometry/world.h"

namespace uavnav::geometry {

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

SceneSummary Summarize(const Scenario& scenario, int samples_per_period) {
  SceneSummary summary;
  summary.name = scenario.name();
  summary.straight_line_length_m = (scenario.goal() - scenario.start()).norm();
  for (const Obstacle& o : scenario.obstacles()) {
    ObstacleSummary s;
    s.name = o.name;
    s.dynamic = o.dynamic;
    s.shape = ToString(o.shape.type);
    s.trajectory = ToString(o.trajectory.params().type);
    s.bounding_radius_m = o.shape.BoundingRadius();
    s.period_s = o.trajectory.period_s();
    const int n = s.period_s > 0 ? samples_per_period : 1;
    s.min_distance_to_line_m = s.min_start_clearance_m = s.min_goal_clearance_m =
        std::numeric_limits<double>::infinity();
    for (int k = 0; k < n; ++k) {
      const double t = s.period_s * k / n;
      const Eigen::Vector3d c = o.trajectory.Position(t);
      s.max_speed_mps = std::max(s.max_speed_mps, o.trajectory.Velocity(t).norm());
      s.min_distance_to_line_m = std::min(
          s.min_distance_to_line_m, DistanceToSegment(c, scenario.start(), scenario.goal()));
      s.min_start_clearance_m = std::min(
          s.min_start_clearance_m, SignedDistanceToShape(o, c, scenario.start(), nullptr));
      s.min_goal_clearance_m = std::min(s.min_goal_clearance_m,
                                        SignedDistanceToShape(o, c, scenario.goal(), nullptr));
    }
    summary.obstacles.push_back(s);
  }
  return summary;
}

}  // namespace uavnav::geometry
