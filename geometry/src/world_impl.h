#pragma once
// World's FCL side, shared by world.cpp (construction, time, single queries) and
// world_nearest.cpp (the culled queries). Private to the geometry module.

#include <algorithm>
#include <memory>
#include <vector>

#include <Eigen/Core>
#include <fcl/geometry/collision_geometry.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/common/types.h>
#include <fcl/narrowphase/distance_request.h>

#include "uavnav/geometry/world.h"

namespace uavnav::geometry {

/** Added to every bound so that the bound's and FCL's rounding (≈ 1e-14 m) never cross it. */
inline constexpr double kBoundSlackM = 1e-6;

/**
 * What a Scenario's obstacles need for queries and never changes: built once per Scenario and
 * shared by every World on it (across threads: FCL only reads them).
 */
struct ObstacleGeometry {
  /** One FCL shape per obstacle, local frame. */
  std::vector<std::shared_ptr<const fcl::CollisionGeometryd>> shapes;
  /** Radius of the smallest sphere about the centre containing the shape, metres. */
  std::vector<double> outer_radius_m;
  /** Radius of the largest sphere about the centre inside the shape, metres. */
  std::vector<double> inner_radius_m;
  /** Half extents of the world-frame box about the centre containing the shape (its fixed
   * orientation applied), metres. */
  std::vector<Eigen::Vector3d> half_extents_m;
  /** A sphere containing every centre position of the obstacle's motion (any phase). */
  std::vector<Eigen::Vector3d> sweep_center_m;
  /** Its radius, metres (0 for an obstacle that does not move). */
  std::vector<double> sweep_radius_m;
};

/** The scenario's ObstacleGeometry, built on first use and shared while any World holds it. */
std::shared_ptr<const ObstacleGeometry> SharedObstacleGeometry(
    const std::shared_ptr<const Scenario>& scenario);

// FCL objects: the shared geometry, the UAV sphere, and the cached pose of every posed obstacle.
struct World::Impl {
  std::shared_ptr<const ObstacleGeometry> geometry;
  std::shared_ptr<fcl::Sphered> uav;
  std::vector<fcl::Transform3d> poses;
  fcl::DistanceRequestd request;
};

/**
 * Lower bound on the signed distance from p to obstacle i's surface (centre at d = p − centre
 * away): the larger of the signed distances to its bounding sphere and its bounding box, both
 * convex supersets of a shape that is star-shaped about its centre.
 */
inline double ShapeDistanceLowerBound(const ObstacleGeometry& g, int i, const Eigen::Vector3d& d) {
  const double sphere = d.norm() - g.outer_radius_m[i];
  const Eigen::Vector3d q = d.cwiseAbs() - g.half_extents_m[i];
  const double box = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  return std::max(sphere, box);
}

}  // namespace uavnav::geometry
