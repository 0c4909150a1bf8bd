#include "layout_constraints.h"

#include <algorithm>
#include <cmath>

#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/scene_summary.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry::internal {
namespace {

// Spacing of the samples along the start-goal segment for the cut test, metres.
constexpr double kSegmentStepM = 0.05;

}  // namespace

double SegmentDistance(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d center = o.trajectory.Position(0.0);
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / kSegmentStepM)));
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k <= n; ++k) {
    best = std::min(best, SignedDistanceToShape(o, center, a + (b - a) * (k / double(n)), nullptr));
  }
  return best;
}

MotionCheck CheckMotion(const Obstacle& o, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        int samples) {
  MotionCheck m;
  const double period = o.trajectory.period_s();
  const int n = period > 0 ? samples : 1;
  double v_max = 0.0;
  for (int k = 0; k < n; ++k) {
    const double t = period * k / n;
    const Eigen::Vector3d c = o.trajectory.Position(t);
    v_max = std::max(v_max, o.trajectory.Velocity(t).norm());
    m.line_distance_m = std::min(m.line_distance_m, DistanceToSegment(c, a, b));
    m.start_clearance_m = std::min(m.start_clearance_m, SignedDistanceToShape(o, c, a, nullptr));
    m.goal_clearance_m = std::min(m.goal_clearance_m, SignedDistanceToShape(o, c, b, nullptr));
  }
  // The distance to a point is 1-Lipschitz in the centre; between samples the centre moves at
  // most v·Δt (v_max is sampled too: take 1 % more).
  const double drift = period > 0 ? 1.01 * v_max * period / (2.0 * n) : 0.0;
  m.start_clearance_m -= drift;
  m.goal_clearance_m -= drift;
  return m;
}

std::string CheckStatic(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                        const LayoutConstraints& limits, const std::vector<Obstacle>& statics,
                        const std::vector<Obstacle>& fixed_dynamic, std::string* detail) {
  for (const Obstacle& o : statics) {
    const Eigen::Vector3d c = o.trajectory.Position(0.0);
    const double clearance =
        std::min(SignedDistanceToShape(o, c, a, nullptr), SignedDistanceToShape(o, c, b, nullptr));
    if (clearance < limits.endpoint_clearance_m) {
      *detail = "static obstacle " + o.name + " " + core::FormatNumber(clearance) +
                " m from the start or goal";
      return "endpoint_clearance";
    }
  }
  for (const Obstacle& o : fixed_dynamic) {
    const MotionCheck m = CheckMotion(o, a, b, limits.samples_per_period);
    if (std::min(m.start_clearance_m, m.goal_clearance_m) < limits.endpoint_clearance_m) {
      *detail = "moving obstacle " + o.name + " too close to the start or goal";
      return "endpoint_clearance";
    }
    if (m.line_distance_m > limits.dynamic_line_distance_m) {
      *detail = "moving obstacle " + o.name + " never within " +
                core::FormatNumber(limits.dynamic_line_distance_m) + " m of the segment";
      return "dynamic_line_distance";
    }
  }
  const double cut = limits.uav_radius_m + limits.safety_distance_m;
  int cutting = 0;
  for (const Obstacle& o : statics) {
    // Far from the segment (a map's many pieces): not cutting, without sampling it.
    if (DistanceToSegment(o.trajectory.Position(0.0), a, b) - o.shape.BoundingRadius() >= cut) {
      continue;
    }
    cutting += SegmentDistance(o, a, b) < cut;
  }
  if (cutting < limits.cutting_static) {
    *detail = std::to_string(cutting) + " of the required " +
              std::to_string(limits.cutting_static) + " static obstacles cut the segment";
    return "cutting_static";
  }
  return std::string();
}

}  // namespace uavnav::geometry::internal
