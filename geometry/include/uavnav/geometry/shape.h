#pragma once
/**
 * @file
 * Obstacle shapes.
 */

#include <memory>
#include <string>

#include <Eigen/Core>

#include "uavnav/core/enum_names.h"

namespace uavnav::geometry {

struct TriangleMesh;
struct BoxSet;

/**
 * The primitive kinds FCL answers in closed form against the UAV sphere (NOTES.md), and the
 * two chunks of map files (docs/map_files.md; never named in a scenario's obstacle lists): a
 * triangle mesh's (kMesh, triangle_mesh.h) and an OctoMap's voxels merged into boxes (kBoxSet,
 * box_set.h), answered by their own closed forms.
 */
enum class ShapeType { kSphere, kBox, kCylinder, kMesh, kBoxSet };

/** The names of the shape kinds a file may name: "sphere", "box", "cylinder" (not "mesh"). */
const core::EnumNames<ShapeType>& ShapeTypeNames();

/** "sphere", "box", "cylinder", "mesh" or "voxels" (kBoxSet). */
std::string ToString(ShapeType type);

/**
 * An obstacle's geometry in its local frame, centred at the origin. A cylinder's axis is the
 * local z axis. Only the fields of the given type are used.
 */
struct Shape {
  /** Which shape; selects the fields below that apply. */
  ShapeType type = ShapeType::kSphere;
  /** Sphere or cylinder radius, metres. */
  double radius_m = 1.0;
  /** Box full edge lengths along local x, y, z, metres. */
  Eigen::Vector3d box_size_m = Eigen::Vector3d::Ones();
  /** Cylinder full height along local z, metres. */
  double height_m = 1.0;
  /** The triangles of a kMesh chunk, local frame (shared, immutable); null otherwise. */
  std::shared_ptr<const TriangleMesh> mesh;
  /** The boxes of a kBoxSet chunk, local frame (shared, immutable); null otherwise. */
  std::shared_ptr<const BoxSet> boxes;

  /** Radius of the smallest sphere about the centre that contains the shape, metres. */
  double BoundingRadius() const;
  /**
   * Half extents of the smallest world-frame box about the centre that contains the shape
   * turned by `rotation` (local to world), metres.
   */
  Eigen::Vector3d WorldHalfExtents(const Eigen::Matrix3d& rotation) const;
};

/**
 * Rotation R = Rz(yaw)·Ry(pitch)·Rx(roll) (the ROS convention); angles in radians.
 */
Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw);

}  // namespace uavnav::geometry
