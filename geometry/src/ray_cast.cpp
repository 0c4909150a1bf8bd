#include "uavnav/geometry/ray_cast.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "small_buffer.h"
#include "uavnav/geometry/box_set.h"  // RayEntersLocalBox

namespace uavnav::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// The index rules a shape out only beyond the range plus this, metres: the hits' rounding
// (≈ 1e-12 m at a kilometre) never crosses it.
constexpr double kIndexSlackM = 1e-6;

void CheckRay(const char* where, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              double max_range_m) {
  if (!origin.allFinite()) {
    throw std::invalid_argument(std::string(where) + ": origin must be finite");
  }
  if (!direction.allFinite() || std::abs(direction.squaredNorm() - 1.0) > 2e-6) {
    throw std::invalid_argument(std::string(where) + ": direction must be a finite unit vector");
  }
  if (!(max_range_m > 0.0)) {
    std::ostringstream what;
    what << where << ": max_range must be > 0, got " << max_range_m;
    throw std::invalid_argument(what.str());
  }
}

}  // namespace

RayScene::Prepared RayScene::Prepare(const Obstacle& obstacle, const Eigen::Vector3d& center) {
  Prepared s;
  s.type = obstacle.shape.type;
  s.center = center;
  s.world_to_local = obstacle.rotation.transpose();
  s.bounding_radius = obstacle.shape.BoundingRadius();
  const Eigen::Vector3d half_extents = obstacle.shape.WorldHalfExtents(obstacle.rotation);
  s.box.lo = center - half_extents;
  s.box.hi = center + half_extents;
  switch (s.type) {
    case ShapeType::kSphere:
      s.radius = obstacle.shape.radius_m;
      break;
    case ShapeType::kBox:
      s.half = 0.5 * obstacle.shape.box_size_m;
      break;
    case ShapeType::kCylinder:
      s.radius = obstacle.shape.radius_m;
      s.half = Eigen::Vector3d(0.0, 0.0, 0.5 * obstacle.shape.height_m);
      break;
    case ShapeType::kMesh:
      s.mesh = obstacle.shape.mesh;
      break;
    case ShapeType::kBoxSet:
      s.boxes = obstacle.shape.boxes;
      break;
  }
  return s;
}

Eigen::Vector3d RayScene::ToLocal(const Prepared& s, const Eigen::Vector3d& origin) {
  // A sphere is symmetric: its rotation is not applied.
  return s.type == ShapeType::kSphere ? Eigen::Vector3d(origin - s.center)
                                      : Eigen::Vector3d(s.world_to_local * (origin - s.center));
}

Eigen::Vector3d RayScene::DirectionToLocal(const Prepared& s, const Eigen::Vector3d& direction) {
  return s.type == ShapeType::kSphere ? direction : Eigen::Vector3d(s.world_to_local * direction);
}

double RayScene::Hit(const Prepared& s, const Eigen::Vector3d& origin,
                     const Eigen::Vector3d& direction) {
  return HitLocal(s, ToLocal(s, origin), DirectionToLocal(s, direction));
}

double RayScene::HitLocal(const Prepared& s, const Eigen::Vector3d& q, const Eigen::Vector3d& e) {
  switch (s.type) {
    case ShapeType::kSphere: {
      // |q + t·e|² = r² with |e| = 1: t² + 2bt + c = 0.
      const double b = q.dot(e);
      const double c = q.squaredNorm() - s.radius * s.radius;
      if (c <= 0.0) return 0.0;
      const double disc = b * b - c;
      // Outside with b > 0 both roots are negative: the sphere is behind.
      if (disc < 0.0 || b > 0.0) return kInf;
      return -b - std::sqrt(disc);
    }
    case ShapeType::kBox:
      return RayEntersLocalBox(s.half, q, e);
    case ShapeType::kCylinder: {
      const double r2 = s.radius * s.radius;
      const double hh = s.half.z();
      const double rho2 = q.x() * q.x() + q.y() * q.y();
      if (rho2 <= r2 && std::abs(q.z()) <= hh) return 0.0;
      double best = kInf;
      // Lateral surface: |q_xy + t·e_xy|² = r², entry root, within the caps' heights.
      const double a = e.x() * e.x() + e.y() * e.y();
      if (a > 0.0) {
        const double b = q.x() * e.x() + q.y() * e.y();
        const double c = rho2 - r2;
        const double disc = b * b - a * c;
        if (disc >= 0.0) {
          const double t = (-b - std::sqrt(disc)) / a;
          if (t >= 0.0 && std::abs(q.z() + t * e.z()) <= hh) best = t;
        }
      }
      // The two caps z = ±hh, within the radius.
      if (e.z() != 0.0) {
        for (const double z : {-hh, hh}) {
          const double t = (z - q.z()) / e.z();
          if (t < 0.0 || t >= best) continue;
          const double x = q.x() + t * e.x();
          const double y = q.y() + t * e.y();
          if (x * x + y * y <= r2) best = t;
        }
      }
      return best;
    }
    case ShapeType::kMesh:
      return s.mesh ? RayHitMesh(*s.mesh, q, e) : kInf;
    case ShapeType::kBoxSet:
      return s.boxes ? RayHitBoxSet(*s.boxes, q, e) : kInf;
  }
  return kInf;
}

double RayCastObstacle(const Obstacle& obstacle, const Eigen::Vector3d& center,
                       const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double max_range_m) {
  CheckRay("RayCastObstacle", origin, direction, max_range_m);
  return std::min(RayScene::Hit(RayScene::Prepare(obstacle, center), origin, direction),
                  max_range_m);
}

double RayCastBoxInterior(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                          const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                          double max_range_m) {
  CheckRay("RayCastBoxInterior", origin, direction, max_range_m);
  if (!lo.allFinite() || !hi.allFinite() || (lo.array() > hi.array()).any()) {
    throw std::invalid_argument("RayCastBoxInterior: the box needs finite lo <= hi");
  }
  if ((origin.array() < lo.array()).any() || (origin.array() > hi.array()).any()) return 0.0;
  double best = max_range_m;
  for (int i = 0; i < 3; ++i) {
    if (direction[i] > 0.0) {
      best = std::min(best, (hi[i] - origin[i]) / direction[i]);
    } else if (direction[i] < 0.0) {
      best = std::min(best, (lo[i] - origin[i]) / direction[i]);
    }
  }
  return best;
}

double RayCast(const World& world, const Eigen::Vector3d& origin,
               const Eigen::Vector3d& direction, double max_range_m, RayTargets targets) {
  CheckRay("RayCast", origin, direction, max_range_m);
  const auto& obstacles = world.scenario().obstacles();
  double best = max_range_m;
  // In active() order, as every obstacle would be: the same minimum, to the sign of a zero.
  world.ForEachOnRay(origin, direction, max_range_m, targets == RayTargets::kStatic, [&](int i) {
    best = std::min(best, RayScene::Hit(RayScene::Prepare(obstacles[i], world.ObstaclePosition(i)),
                                        origin, direction));
    return true;
  });
  return best;
}

RayScene RayScene::FromWorld(const World& world, RayTargets targets) {
  RayScene scene;
  const auto& obstacles = world.scenario().obstacles();
  for (int i : world.active()) {
    if (targets == RayTargets::kStatic && obstacles[i].dynamic) continue;
    scene.Add(obstacles[i], world.ObstaclePosition(i));
  }
  if (!world.indexed()) {
    scene.set_indexed(false);
  } else if (targets == RayTargets::kStatic) {
    // The static obstacles are added in index order (active() lists them first, ascending):
    // the World's hierarchy over them has the same ids and the same boxes.
    scene.index_ = world.static_index();
    scene.indexed_count_ = scene.size();
  } else {
    scene.BuildIndex();
  }
  return scene;
}

void RayScene::BuildIndex() {
  std::vector<Aabb> boxes;
  std::vector<int> ids;
  for (size_t k = 0; k < shapes_.size(); ++k) {
    boxes.push_back(shapes_[k].box);
    ids.push_back(static_cast<int>(k));
  }
  index_ = std::make_shared<const AabbTree>(boxes, ids);
  indexed_count_ = size();
}

template <class Keep, class Buffer>
void RayScene::Candidates(const Keep& keep, Buffer* out) const {
  index_->Traverse(keep, [out](int k) {
    out->push_back(k);
    return true;
  });
  for (int k = indexed_count_; k < size(); ++k) out->push_back(k);
  std::sort(out->begin(), out->end());
}

void RayScene::Add(const Obstacle& obstacle, const Eigen::Vector3d& center) {
  shapes_.push_back(Prepare(obstacle, center));
}

double RayScene::Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                      double max_range_m) const {
  CheckRay("RayScene::Cast", origin, direction, max_range_m);
  double best = max_range_m;
  if (!UsesIndex()) {
    for (const Prepared& s : shapes_) best = std::min(best, Hit(s, origin, direction));
    return best;
  }
  const Eigen::Vector3d inverse = direction.cwiseInverse();
  SmallBuffer<int, 64> candidates;
  Candidates(
      [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
        return !(RayEntersBox(Eigen::Vector3d(lo.array() - kIndexSlackM),
                              Eigen::Vector3d(hi.array() + kIndexSlackM), origin, inverse) >
                 max_range_m + kIndexSlackM);
      },
      &candidates);
  for (int k : candidates) best = std::min(best, Hit(shapes_[k], origin, direction));
  return best;
}

void RayScene::CastMany(const Eigen::Vector3d& origin,
                        const std::vector<Eigen::Vector3d>& directions, double max_range_m,
                        double* ranges_out) const {
  for (const Eigen::Vector3d& d : directions) CheckRay("RayScene::CastMany", origin, d, max_range_m);
  const int n = static_cast<int>(directions.size());
  std::fill(ranges_out, ranges_out + n, max_range_m);
  const auto cast = [&](const Prepared& s) {
    // A shape entirely beyond the range cannot be hit by any ray.
    const double reach = max_range_m + s.bounding_radius;
    if ((origin - s.center).squaredNorm() > reach * reach) return;
    const Eigen::Vector3d q = ToLocal(s, origin);
    for (int j = 0; j < n; ++j) {
      ranges_out[j] = std::min(ranges_out[j], HitLocal(s, q, DirectionToLocal(s, directions[j])));
    }
  };
  if (!UsesIndex()) {
    for (const Prepared& s : shapes_) cast(s);
    return;
  }
  // Only the shapes whose box comes within the range, in their order: the same minima.
  SmallBuffer<int, 64> candidates;
  Candidates(
      [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
        return !(SignedDistanceToBox(lo, hi, origin) > max_range_m + kIndexSlackM);
      },
      &candidates);
  for (int k : candidates) cast(shapes_[k]);
}

}  // namespace uavnav::geometry
