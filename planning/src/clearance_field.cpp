#include <algorithm>
#include <cmath>
#include <limits>

#include "planning_internal.h"

namespace uavnav::planning {

namespace {

/** Distance from p to the segment a-b, metres. */
double SegmentDistance(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                       const Eigen::Vector3d& p) {
  const Eigen::Vector3d ab = b - a;
  const double length2 = ab.squaredNorm();
  const double u = length2 > 0.0 ? std::clamp((p - a).dot(ab) / length2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

// Slack of a bound that decides to skip an exact query: the bound and a sample's exact value
// may round differently.
constexpr double kBoundSlackM = 1e-9;

}  // namespace

ClearanceField::ClearanceField(const geometry::World* world, double uav_radius_m,
                               const std::vector<SphereObstacle>* frozen,
                               const std::vector<SphereObstacle>* extra)
    : world_(world), uav_radius_m_(uav_radius_m) {
  for (const auto* list : {frozen, extra}) {
    if (list != nullptr) spheres_.insert(spheres_.end(), list->begin(), list->end());
  }
  const auto& obstacles = world_->scenario().obstacles();
  for (int i = 0; i < world_->scenario().num_static(); ++i) {
    const geometry::Obstacle& o = obstacles[i];
    StaticBound bound;
    bound.center = world_->ObstaclePosition(i);
    bound.bounding_radius_m = o.shape.BoundingRadius();
    // A capsule that contains the shape: a tall cylinder's or a long box's bounding sphere
    // reaches far beyond its sides.
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    double half_length = 0.0, radius = o.shape.radius_m;
    if (o.shape.type == geometry::ShapeType::kCylinder) {
      half_length = 0.5 * o.shape.height_m;
    } else if (o.shape.type == geometry::ShapeType::kBox) {
      // Along the longest edge; the cross-section's half diagonal as the radius.
      int k = 0;
      o.shape.box_size_m.maxCoeff(&k);
      axis = Eigen::Vector3d::Unit(k);
      half_length = 0.5 * o.shape.box_size_m[k];
      radius = 0.5 * std::sqrt(o.shape.box_size_m.squaredNorm() -
                               o.shape.box_size_m[k] * o.shape.box_size_m[k]);
    }
    axis = o.rotation * axis;
    bound.axis_start = bound.center - half_length * axis;
    bound.axis_end = bound.center + half_length * axis;
    bound.capsule_radius_m = radius;
    statics_.push_back(bound);
  }
}

bool ClearanceField::StaticBoundAtLeast(int i, const Eigen::Vector3d& p,
                                        double required_m) const {
  const StaticBound& b = statics_[i];
  // The bounding sphere's clearance is a lower bound of the shape's, and so is the capsule's.
  if ((p - b.center).norm() - b.bounding_radius_m - uav_radius_m_ >= required_m) return true;
  return SegmentDistance(b.axis_start, b.axis_end, p) - b.capsule_radius_m - uav_radius_m_ >=
         required_m + kBoundSlackM;
}

bool ClearanceField::ClearanceAtLeast(const Eigen::Vector3d& p, double required_m) const {
  for (const SphereObstacle& s : spheres_) {
    if ((p - s.center).norm() - s.radius_m - uav_radius_m_ < required_m) return false;
  }
  for (size_t i = 0; i < statics_.size(); ++i) {
    if (StaticBoundAtLeast(static_cast<int>(i), p, required_m)) continue;
    if (world_->ClearanceTo(static_cast<int>(i), p).distance_m < required_m) return false;
  }
  return true;
}

void ClearanceField::NearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 double required_m, std::vector<int>* near) const {
  near->clear();
  const double reach = required_m + uav_radius_m_ + kBoundSlackM;
  for (size_t i = 0; i < spheres_.size(); ++i) {
    if (SegmentDistance(a, b, spheres_[i].center) - spheres_[i].radius_m < reach) {
      near->push_back(static_cast<int>(i));
    }
  }
  for (size_t i = 0; i < statics_.size(); ++i) {
    if (SegmentDistance(a, b, statics_[i].center) - statics_[i].bounding_radius_m < reach) {
      near->push_back(static_cast<int>(spheres_.size() + i));
    }
  }
}

bool ClearanceField::ClearanceAtLeast(const Eigen::Vector3d& p, double required_m,
                                      const std::vector<int>& near) const {
  const int num_spheres = static_cast<int>(spheres_.size());
  for (int index : near) {
    if (index < num_spheres) {
      const SphereObstacle& s = spheres_[index];
      if ((p - s.center).norm() - s.radius_m - uav_radius_m_ < required_m) return false;
      continue;
    }
    const int i = index - num_spheres;
    if (StaticBoundAtLeast(i, p, required_m)) continue;
    if (world_->ClearanceTo(i, p).distance_m < required_m) return false;
  }
  return true;
}

double ClearanceField::Clearance(const Eigen::Vector3d& p) const {
  double best = std::numeric_limits<double>::infinity();
  const int num_static = world_->scenario().num_static();
  for (int i = 0; i < num_static; ++i) best = std::min(best, world_->ClearanceTo(i, p).distance_m);
  for (const SphereObstacle& s : spheres_) {
    best = std::min(best, (p - s.center).norm() - s.radius_m - uav_radius_m_);
  }
  return best;
}

}  // namespace uavnav::planning
