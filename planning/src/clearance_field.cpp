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
// The sphere index rules a sphere out only this far beyond the range, metres.
constexpr double kIndexSlackM = 1e-6;

}  // namespace

ClearanceField::ClearanceField(const geometry::World* world, double uav_radius_m,
                               const std::vector<SphereObstacle>* frozen,
                               const std::vector<SphereObstacle>* extra, bool index_spheres)
    : world_(world), uav_radius_m_(uav_radius_m) {
  for (const auto* list : {frozen, extra}) {
    if (list != nullptr) spheres_.insert(spheres_.end(), list->begin(), list->end());
  }
  if (index_spheres && world_->indexed() && spheres_.size() >= kSphereIndexMin) {
    std::vector<geometry::Aabb> boxes(spheres_.size());
    std::vector<int> ids(spheres_.size());
    for (size_t k = 0; k < spheres_.size(); ++k) {
      boxes[k].lo = spheres_[k].center.array() - spheres_[k].radius_m;
      boxes[k].hi = spheres_[k].center.array() + spheres_[k].radius_m;
      ids[k] = static_cast<int>(k);
    }
    sphere_index_ = geometry::AabbTree(boxes, ids);
    spheres_indexed_ = true;
  }
}

bool ClearanceField::StaticClears(int i, const Eigen::Vector3d& p, double required_m) const {
  // Lower bounds first (the box and bounding sphere, then the analytic distance), each ≤ the
  // exact clearance: they only spare exact queries, never change an answer.
  const Eigen::Vector3d center = world_->ObstaclePosition(i);
  if (world_->ClearanceLowerBound(i, p, center) >= required_m) return true;
  if (world_->TightClearanceLowerBound(i, p, center) >= required_m) return true;
  return !(world_->ClearanceTo(i, p).distance_m < required_m);
}

bool ClearanceField::ClearanceAtLeast(const Eigen::Vector3d& p, double required_m) const {
  if (spheres_indexed_) {
    const double reach = required_m + uav_radius_m_ + kIndexSlackM;
    const bool clear = sphere_index_.VisitNear(p, reach, [&](int k) {
      return !(SphereClearance(static_cast<size_t>(k), p) < required_m);
    });
    if (!clear) return false;
  } else {
    for (size_t k = 0; k < spheres_.size(); ++k) {
      if (SphereClearance(k, p) < required_m) return false;
    }
  }
  bool clear = true;
  world_->ForEachStaticWithin(p, required_m, [&](int i) {
    clear = StaticClears(i, p, required_m);
    return clear;
  });
  return clear;
}

void ClearanceField::NearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                 double required_m, std::vector<int>* near) const {
  near->clear();
  const double reach = required_m + uav_radius_m_ + kBoundSlackM;
  const auto sphere_near = [&](int k) {
    const SphereObstacle& s = spheres_[static_cast<size_t>(k)];
    if (SegmentDistance(a, b, s.center) - s.radius_m < reach) near->push_back(k);
    return true;
  };
  if (spheres_indexed_) {
    sphere_index_.VisitNearSegment(a, b, reach + kIndexSlackM, sphere_near);
  } else {
    for (size_t k = 0; k < spheres_.size(); ++k) sphere_near(static_cast<int>(k));
  }
  const int num_spheres = static_cast<int>(spheres_.size());
  const auto& obstacles = world_->scenario().obstacles();
  world_->ForEachStaticNearSegment(a, b, required_m, [&](int i) {
    if (SegmentDistance(a, b, world_->ObstaclePosition(i)) - obstacles[i].shape.BoundingRadius() <
        reach) {
      near->push_back(num_spheres + i);
    }
    return true;
  });
  std::sort(near->begin(), near->end());
}

bool ClearanceField::ObstacleClears(int index, const Eigen::Vector3d& p, double required_m) const {
  const int num_spheres = static_cast<int>(spheres_.size());
  if (index < num_spheres) return !(SphereClearance(static_cast<size_t>(index), p) < required_m);
  return StaticClears(index - num_spheres, p, required_m);
}

bool ClearanceField::ClearanceAtLeast(const Eigen::Vector3d& p, double required_m,
                                      const std::vector<int>& near) const {
  for (int index : near) {
    if (!ObstacleClears(index, p, required_m)) return false;
  }
  return true;
}

void ClearanceField::StateReaches(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                  double required_m, int n, const std::vector<int>& near,
                                  std::vector<Reach>* out) const {
  out->clear();
  const int num_spheres = static_cast<int>(spheres_.size());
  const auto& obstacles = world_->scenario().obstacles();
  const Eigen::Vector3d d = b - a;
  const double dd = d.squaredNorm();
  for (int index : near) {
    Eigen::Vector3d center;
    double radius;
    if (index < num_spheres) {
      center = spheres_[static_cast<size_t>(index)].center;
      radius = spheres_[static_cast<size_t>(index)].radius_m;
    } else {
      center = world_->ObstaclePosition(index - num_spheres);
      radius = obstacles[index - num_spheres].shape.BoundingRadius();
    }
    // |a + u·d − c| ≤ R on u ∈ [lo, hi]: outside it the bounding sphere clears required_m.
    const double reach = radius + uav_radius_m_ + required_m + kIndexSlackM;
    const Eigen::Vector3d w = a - center;
    double lo = 0.0, hi = 1.0;
    if (dd > 0.0) {
      const double half_b = w.dot(d);
      const double disc = half_b * half_b - dd * (w.squaredNorm() - reach * reach);
      if (disc < 0.0) continue;
      const double root = std::sqrt(disc);
      lo = (-half_b - root) / dd;
      hi = (-half_b + root) / dd;
    } else if (w.norm() > reach) {
      continue;
    }
    // One state more either side: the states' interpolation and the roots round differently.
    const double first = std::max(1.0, std::floor(lo * n) - 1.0);
    const double last = std::min(static_cast<double>(n), std::ceil(hi * n) + 1.0);
    if (first > last) continue;
    out->push_back({index, static_cast<int>(first), static_cast<int>(last)});
  }
  std::sort(out->begin(), out->end(), [](const Reach& x, const Reach& y) {
    return x.first_state < y.first_state || (x.first_state == y.first_state && x.index < y.index);
  });
}

double ClearanceField::Clearance(const Eigen::Vector3d& p) const {
  // The minimum of every clearance, in any order (none is NaN or −0).
  double best = world_->MinStaticClearance(p);
  if (!spheres_indexed_) {
    for (size_t k = 0; k < spheres_.size(); ++k) best = std::min(best, SphereClearance(k, p));
    return best;
  }
  // Depth first, a subtree skipped once its box cannot beat the best so far.
  sphere_index_.Traverse(
      [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
        return !(geometry::SignedDistanceToBox(lo, hi, p) - uav_radius_m_ - kIndexSlackM > best);
      },
      [&](int k) {
        best = std::min(best, SphereClearance(static_cast<size_t>(k), p));
        return true;
      });
  return best;
}

}  // namespace uavnav::planning
