#pragma once
// Helpers for the planning tests: scenes written as YAML, closed-form clearances (independent of
// FCL and of the library), and the DESIGN §3 kinematics for closed-loop controller tests.

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"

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

/** What a closed-loop run of a controller did. */
struct Flight {
  bool reached = false;  // came within 1 m of the goal (DESIGN §3 success)
  int steps = 0;
  double min_clearance_m = std::numeric_limits<double>::infinity();  // closed form, static only
  double max_command_error = 0.0;  // worst violation of the default command limits, m/s
  std::vector<Eigen::Vector3d> trajectory;
};

/**
 * Flies `controller` (Reset(start, goal), Command(t, p, v, world)) from the scene's start with
 * dt = 0.1 s and 4 m/s² per-axis acceleration (DESIGN §3) for at most max_steps.
 */
template <class Controller>
Flight Fly(Controller& controller, const std::shared_ptr<const geometry::Scenario>& scene,
           int max_steps = 500) {
  geometry::World world(scene, 0.3);
  Flight flight;
  Eigen::Vector3d p = scene->start(), v = Eigen::Vector3d::Zero();
  controller.Reset(p, scene->goal());
  for (int k = 0; k < max_steps; ++k) {
    const double t = 0.1 * k;
    world.SetTime(t);
    const Eigen::Vector3d command = controller.Command(t, p, v, world);
    flight.max_command_error = std::max({flight.max_command_error, std::abs(command.x()) - 1.5,
                                         std::abs(command.y()) - 1.5, command.z() - 1.5,
                                         -command.z(), command.allFinite() ? 0.0 : 1e9});
    KinematicStep(command, 0.1, 4.0, *scene, &p, &v);
    flight.trajectory.push_back(p);
    flight.min_clearance_m = std::min(flight.min_clearance_m, TrueStaticClearance(*scene, p, 0.3));
    flight.steps = k + 1;
    if ((p - scene->goal()).norm() < 1.0) {
      flight.reached = true;
      break;
    }
  }
  return flight;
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

// Two staggered full-height pillars and a sphere, with gaps of >= 6 m between them: no trap for
// a potential field (which stalls where two obstacles leave less than twice the safety distance).
inline const char* kSlalomScene = R"(
name: slalom
bounds: {min: [0, 0, 0], max: [40, 20, 15]}
start: [4, 10, 5]
goal: [36, 10, 7]
static_obstacles:
  - {name: pillar_a, shape: cylinder, radius: 2.0, height: 15, position: [13, 9, 7.5]}
  - {name: pillar_b, shape: cylinder, radius: 2.5, height: 15, position: [24, 11.5, 7.5]}
  - {name: ball, shape: sphere, radius: 1.5, position: [31, 8, 6]}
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
