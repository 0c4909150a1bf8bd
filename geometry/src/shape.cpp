#include "uavnav/geometry/shape.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/triangle_mesh.h"

namespace uavnav::geometry {

const core::EnumNames<ShapeType>& ShapeTypeNames() {
  static const core::EnumNames<ShapeType> names{
      {ShapeType::kSphere, "sphere"}, {ShapeType::kBox, "box"}, {ShapeType::kCylinder, "cylinder"}};
  return names;
}

std::string ToString(ShapeType type) {
  if (type == ShapeType::kMesh) return "mesh";
  if (type == ShapeType::kBoxSet) return "voxels";
  return ShapeTypeNames().ToString(type);
}

double Shape::BoundingRadius() const {
  switch (type) {
    case ShapeType::kSphere:
      return radius_m;
    case ShapeType::kBox:
      return 0.5 * box_size_m.norm();
    case ShapeType::kCylinder:
      return std::hypot(radius_m, 0.5 * height_m);
    case ShapeType::kMesh:
      return mesh ? mesh->bounding_radius_m : 0.0;
    case ShapeType::kBoxSet:
      return boxes ? boxes->bounding_radius_m : 0.0;
  }
  return 0.0;
}

Eigen::Vector3d Shape::WorldHalfExtents(const Eigen::Matrix3d& rotation) const {
  switch (type) {
    case ShapeType::kSphere:
      return Eigen::Vector3d::Constant(radius_m);
    case ShapeType::kBox:
      return rotation.cwiseAbs() * (0.5 * box_size_m);
    case ShapeType::kCylinder: {
      // Along world axis j: the axis' share of the half height plus the rim's reach.
      Eigen::Vector3d e;
      for (int j = 0; j < 3; ++j) {
        const double a = std::abs(rotation(j, 2));
        e[j] = a * 0.5 * height_m + radius_m * std::sqrt(std::max(0.0, 1.0 - a * a));
      }
      return e;
    }
    case ShapeType::kMesh: {
      // The turned vertices' largest reach along each world axis (exact; the box is symmetric).
      Eigen::Vector3d e = Eigen::Vector3d::Zero();
      if (!mesh) return e;
      if (rotation.isIdentity(0.0)) return mesh->half_extents_m;
      for (const Eigen::Vector3d& v : mesh->vertices) e = e.cwiseMax((rotation * v).cwiseAbs());
      return e;
    }
    case ShapeType::kBoxSet:
      return boxes ? boxes->WorldHalfExtents(rotation) : Eigen::Vector3d::Zero();
  }
  return Eigen::Vector3d::Zero();
}

Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace uavnav::geometry
