#pragma once
// World's FCL side, shared by world.cpp (construction, time, single queries) and
// world_nearest.cpp (the culled queries). Private to the geometry module.

#include <algorithm>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <fcl/geometry/collision_geometry.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/common/types.h>
#include <fcl/narrowphase/distance_request.h>

#include "uavnav/geometry/aabb_tree.h"
#include "uavnav/geometry/world.h"
#include "small_buffer.h"

namespace uavnav::geometry {

/**
 * Taken off every lower bound (added to upper ones) so that rounding never crosses it: the
 * bounds' and FCL's own rounding is ≈ 1e-14 m, and FCL's closed forms agree with the analytic
 * signed distance to within 3.6e-14 m (5.3 M random queries near every obstacle of paper_test
 * and 20 generated and mission layouts).
 */
inline constexpr double kBoundSlackM = 1e-6;

inline constexpr double kInf = std::numeric_limits<double>::infinity();

/**
 * How a candidate's bound was made, loosest first: from its motion's sweep sphere (its centre
 * not evaluated yet), from the cheap bound at its centre, from the analytic distance.
 */
enum class Stage : char { kSweep, kCheap, kTight };

/** The k-th entry's clearance of a list with n of at most k entries (+inf while not full). */
inline double KthDistance(const ObstacleClearance* list, int n, int k) {
  return n < k ? kInf : list[k - 1].distance_m;
}

/**
 * Inserts c into the ascending list out[0..*n) of at most k entries, ordered by (distance,
 * rank): a stable insertion in active() order gives the same lists whatever the visiting order.
 */
inline void InsertRanked(const ObstacleClearance& c, const std::vector<int>& rank, int k,
                         ObstacleClearance* out, int* n) {
  const auto before = [&](const ObstacleClearance& a, const ObstacleClearance& b) {
    return a.distance_m < b.distance_m ||
           (a.distance_m == b.distance_m && rank[a.obstacle] < rank[b.obstacle]);
  };
  int pos = *n;
  while (pos > 0 && before(c, out[pos - 1])) {
    if (pos < k) out[pos] = out[pos - 1];
    --pos;
  }
  if (pos < k) out[pos] = c;
  if (*n < k) ++*n;
}

/** Which of the cheap bounds ShapeDistanceLowerBound needs for a shape. */
enum class CheapBound : char {
  kSphere,  ///< the bounding sphere lies inside the box: its bound is the larger (spheres)
  kBox,     ///< the box lies inside the bounding sphere (axis-aligned boxes)
  kBoth,    ///< neither (turned boxes, cylinders): the larger of the two
};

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
  /** An upper bound on the centre's speed, m/s (Trajectory::SpeedBound). */
  std::vector<double> speed_bound_mps;
  /** Which cheap bound to take. */
  std::vector<CheapBound> cheap_bound;
  /** The shape (local frame) and the world-to-local rotation, for the analytic distance. */
  std::vector<Shape> shape;
  std::vector<Eigen::Matrix3d> to_local;
  /** The spatial index: the static obstacles (ids: obstacle indices, world-frame boxes). */
  std::shared_ptr<const AabbTree> static_tree;
  /** The dynamic pool: posed ones by their box, moving ones by their sweep's box. */
  std::shared_ptr<const AabbTree> dynamic_tree;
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
  const CheapBound kind = g.cheap_bound[i];
  const double sphere = kind == CheapBound::kBox ? -1e300 : d.norm() - g.outer_radius_m[i];
  if (kind == CheapBound::kSphere) return sphere;
  const Eigen::Vector3d q = d.cwiseAbs() - g.half_extents_m[i];
  const double box = q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  return std::max(sphere, box);
}

/**
 * Lower bound on the signed distance from p to obstacle i's surface wherever its moving centre
 * is: within its sweep sphere grown by extrapolation_s times its speed bound.
 */
inline double SweepDistanceLowerBound(const ObstacleGeometry& g, int i, const Eigen::Vector3d& p,
                                      double extrapolation_s) {
  const double reach = g.sweep_radius_m[i] + extrapolation_s * g.speed_bound_mps[i];
  return (p - g.sweep_center_m[i]).norm() - reach - g.outer_radius_m[i];
}

/**
 * The analytic signed distance from p to obstacle i's surface, d = p − centre: what
 * SignedDistanceToShape computes, without the nearest point (a sphere's is its cheap bound);
 * for a map chunk (mesh, boxes), the signed distance to its world-frame box, a lower bound.
 */
inline double ShapeSignedDistance(const ObstacleGeometry& g, int i, const Eigen::Vector3d& d) {
  const Shape& shape = g.shape[i];
  if (shape.type == ShapeType::kSphere) return d.norm() - shape.radius_m;
  if (shape.type == ShapeType::kMesh || shape.type == ShapeType::kBoxSet) {
    // A lower bound only (the box holds every triangle); the exact distance is the query's.
    const Eigen::Vector3d q = d.cwiseAbs() - g.half_extents_m[i];
    return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
  }
  const Eigen::Vector3d q = g.to_local[i] * d;
  Eigen::Vector2d e;
  if (shape.type == ShapeType::kBox) {
    const Eigen::Vector3d excess = q.cwiseAbs() - 0.5 * shape.box_size_m;
    return excess.cwiseMax(0.0).norm() + std::min(excess.maxCoeff(), 0.0);
  }
  e << std::sqrt(q.x() * q.x() + q.y() * q.y()) - shape.radius_m,
      std::abs(q.z()) - 0.5 * shape.height_m;
  return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
}

}  // namespace uavnav::geometry
