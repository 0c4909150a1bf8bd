#pragma once
/**
 * @file
 * Sets of boxes as obstacle shapes (ShapeType::kBoxSet): one spatially coherent chunk of an
 * OctoMap's occupied voxels, merged into disjoint boxes (map_file.h), axis-aligned in the
 * chunk's local frame. A solid: the signed distance is the smallest of the boxes' (negative
 * inside one), which outside the boxes is the exact distance to their union.
 */

#include <Eigen/Core>
#include <vector>

namespace uavnav::geometry {

/** Disjoint boxes in an obstacle's local frame, with the figures the bounds need. */
struct BoxSet {
  /** Box centres, local frame, metres. */
  std::vector<Eigen::Vector3d> centers;
  /** Their half edge lengths along the local axes, metres (> 0). */
  std::vector<Eigen::Vector3d> halves;
  /** Largest distance from the origin to a box corner, metres (Finalize). */
  double bounding_radius_m = 0.0;
  /** Half extents of the smallest box about the origin, local axes, holding every box. */
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
  /** Distance from the origin to the union's surface, metres (Finalize; 0 inside a box). */
  double origin_to_surface_m = 0.0;

  /** Computes the derived figures above from the boxes. */
  void Finalize();
  /**
   * Half extents of the smallest world-frame box about the origin holding every box turned by
   * `rotation` (local to world), metres.
   */
  Eigen::Vector3d WorldHalfExtents(const Eigen::Matrix3d& rotation) const;
};

/**
 * The smallest signed distance from p (local frame) to a box of the set, metres (negative
 * inside one; +inf for an empty set); writes that box's nearest surface point (local frame)
 * when `nearest` is not null. Closed form per box, as a box obstacle's.
 */
double SignedDistanceToBoxSet(const BoxSet& set, const Eigen::Vector3d& p,
                              Eigen::Vector3d* nearest);

/**
 * Distance along the ray q + t·e (local frame, |e| = 1) to the first box it meets, t ≥ 0 (0
 * when q is inside or on one; the slab method, as a box obstacle's); +inf on a miss.
 */
double RayHitBoxSet(const BoxSet& set, const Eigen::Vector3d& q, const Eigen::Vector3d& e);

/**
 * Where the ray q + t·e, t ≥ 0, enters the box [−half, half] (0 from inside or on it; the slab
 * method), +inf when it misses.
 */
double RayEntersLocalBox(const Eigen::Vector3d& half, const Eigen::Vector3d& q,
                         const Eigen::Vector3d& e);

}  // namespace uavnav::geometry
