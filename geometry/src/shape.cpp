#include "uavnav/geometry/shape.h"

#include <cmath>

#include <Eigen/Geometry>

namespace uavnav::geometry {

const core::EnumNames<ShapeType>& ShapeTypeNames() {
  static const core::EnumNames<ShapeType> names{
      {ShapeType::kSphere, "sphere"}, {ShapeType::kBox, "box"}, {ShapeType::kCylinder, "cylinder"}};
  return names;
}

std::string ToString(ShapeType type) { return ShapeTypeNames().ToString(type); }

double Shape::BoundingRadius() const {
  switch (type) {
    case ShapeType::kSphere:
      return radius_m;
    case ShapeType::kBox:
      return 0.5 * box_size_m.norm();
    case ShapeType::kCylinder:
      return std::hypot(radius_m, 0.5 * height_m);
  }
  return 0.0;
}

Eigen::Matrix3d RotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace uavnav::geometry
