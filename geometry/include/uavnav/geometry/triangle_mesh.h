#pragma once
/**
 * @file
 * Triangle meshes as obstacle shapes (ShapeType::kMesh): one spatially coherent chunk of a map
 * file's mesh, with exact closed-form distances and ray hits.
 *
 * A mesh is a surface, not a solid: its "signed" distance is the unsigned distance to the
 * nearest triangle (never negative), so a UAV sphere collides when it touches a triangle. A
 * closed mesh's inside is not treated as occupied: a UAV can only get there through its
 * surface (a collision), and neither can a planner's motion (docs/map_files.md).
 */

#include <Eigen/Core>
#include <memory>
#include <vector>

namespace uavnav::geometry {

/** A triangle soup in an obstacle's local frame, with the figures the bounds need. */
struct TriangleMesh {
  /** Vertex positions, local frame, metres. */
  std::vector<Eigen::Vector3d> vertices;
  /** Vertex indices of each triangle (counter-clockwise seen from outside, if known). */
  std::vector<Eigen::Vector3i> triangles;
  /** Largest distance from the origin to a vertex, metres (Finalize). */
  double bounding_radius_m = 0.0;
  /** Half extents of the smallest box about the origin, local axes, holding every vertex. */
  Eigen::Vector3d half_extents_m = Eigen::Vector3d::Zero();
  /** Distance from the origin to the nearest surface point, metres (Finalize). */
  double origin_to_surface_m = 0.0;

  /** Computes the derived figures above from vertices and triangles. */
  void Finalize();
};

/** The point of triangle (a, b, c) nearest to p (closed form; Ericson, Real-Time Collision
 * Detection, §5.1.5). A degenerate triangle is handled as its longest edge. */
Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c);

/**
 * Distance from p (local frame) to the nearest triangle of the mesh, metres; +inf for an empty
 * mesh. Writes the nearest surface point (local frame) when `nearest` is not null. Exact up to
 * rounding: the minimum over every triangle of the closed form above.
 */
double DistanceToMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p, Eigen::Vector3d* nearest);

/**
 * Distance along the ray q + t·e (local frame, |e| = 1) to the first triangle it meets, t ≥ 0
 * (Möller–Trumbore, edges and vertices included); +inf on a miss. A ray lying in a triangle's
 * plane is taken as missing that triangle (a set of directions of measure zero: the triangles
 * around it are met at their shared edges).
 */
double RayHitMesh(const TriangleMesh& mesh, const Eigen::Vector3d& q, const Eigen::Vector3d& e);

}  // namespace uavnav::geometry
