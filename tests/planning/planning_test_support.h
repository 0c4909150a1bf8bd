#pragma once
// Helpers for the planning tests: scenes written as YAML, closed-form clearances (independent of
// FCL and of the library), and the DESIGN §3 kinematics for closed-loop controller tests.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include <Eigen/Core>

#include "uavnav/geometry/scenario.h"

namespace uavnav::test {

inline std::shared_ptr<const geometry::Scenario> SceneFromYaml(const std::string& yaml) {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(yaml, "test"));
}

/** Closed-form signed distance from p to obstacle o centred at c. */
inline double TrueSignedDistance(const geometry::Obstacle& o, const Eigen::Vector3d& c,
                                 const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = o.rotation.transpose() * (p - c);
  switch (o.shape.type) {
    case geometry::ShapeType::kSphere:
      return q.norm() - o.shape.radius_m;
    case geometry::ShapeType::kBox: {
      const Eigen::Vector3d e = q.cwiseAbs() - 0.5 * o.shape.box_size_m;
      return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
    }
    case geometry::ShapeType::kCylinder: {
      const Eigen::Vector2d e(std::hypot(q.x(), q.y()) - o.shape.radius_m,
                              std::abs(q.z()) - 0.5 * o.shape.height_m);
      return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

/** Clearance of a UAV sphere of radius r at p to the static obstacles (closed form). */
inline double TrueStaticClearance(const geometry::Scenario& s, const Eigen::Vector3d& p,
                                  double uav_radius_m) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < s.num_static(); ++i) {
    const auto& o = s.obstacles()[i];
    best = std::min(best, TrueSignedDistance(o, o.trajectory.Position(0.0), p) - uav_radius_m);
  }
  return best;
}

/** One step of DESIGN §3 kinematics: per-axis acceleration limit, then p += v dt, z floor. */
inline void KinematicStep(const Eigen::Vector3d& command, double dt, double accel_max,
                          const geometry::Scenario& s, Eigen::Vector3d* p, Eigen::Vector3d* v) {
  const Eigen::Vector3d dv = (command - *v).cwiseMax(-accel_max * dt).cwiseMin(accel_max * dt);
  *v += dv;
  *p += *v * dt;
  Eigen::Vector3d low = s.bounds_min();
  low.z() = std::max(low.z(), s.min_altitude());
  for (int i = 0; i < 3; ++i) {
    if ((*p)[i] < low[i]) {
      (*p)[i] = low[i];
      (*v)[i] = std::max(0.0, (*v)[i]);
    }
    if ((*p)[i] > s.bounds_max()[i]) {
      (*p)[i] = s.bounds_max()[i];
      (*v)[i] = std::min(0.0, (*v)[i]);
    }
  }
}

// A 40 x 20 x 15 m room with one full-height pillar across the straight start-goal line, so a
// path must go around it horizontally, and a sphere off to the side.
inline const char* kPillarScene = R"(
name: pillar
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [4, 10, 5]
goal: [36, 10, 7]
static_obstacles:
  - {name: pillar, shape: cylinder, radius: 3.0, height: 15, position: [20, 10, 7.5]}
  - {name: ball, shape: sphere, radius: 2.0, position: [28, 15, 6]}
  - {name: slab, shape: box, size: [3, 4, 6], position: [11, 6, 3], rpy: [0, 0, 30]}
)";

// The goal sits in a closed box cage (walls 1 m thick, 3.7 m of clearance inside): no path.
inline const char* kCagedGoalScene = R"(
name: cage
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [4, 10, 7]
goal: [30, 10, 7]
static_obstacles:
  - {name: east, shape: box, size: [1, 10, 10], position: [34.5, 10, 7]}
  - {name: west, shape: box, size: [1, 10, 10], position: [25.5, 10, 7]}
  - {name: north, shape: box, size: [10, 1, 10], position: [30, 14.5, 7]}
  - {name: south, shape: box, size: [10, 1, 10], position: [30, 5.5, 7]}
  - {name: floor, shape: box, size: [10, 10, 1], position: [30, 10, 2.5]}
  - {name: roof, shape: box, size: [10, 10, 1], position: [30, 10, 11.5]}
)";

}  // namespace uavnav::test
