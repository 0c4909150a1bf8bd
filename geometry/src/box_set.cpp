#include "uavnav/geometry/box_set.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavnav::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

double RayEntersLocalBox(const Eigen::Vector3d& half, const Eigen::Vector3d& q,
                         const Eigen::Vector3d& e) {
  if ((q.cwiseAbs().array() <= half.array()).all()) return 0.0;
  // Slab method: intersect the parameter intervals of the three closed slabs.
  double t_near = -kInf, t_far = kInf;
  for (int i = 0; i < 3; ++i) {
    if (e[i] == 0.0) {
      if (std::abs(q[i]) > half[i]) return kInf;
      continue;
    }
    const double inv = 1.0 / e[i];
    double t1 = (-half[i] - q[i]) * inv;
    double t2 = (half[i] - q[i]) * inv;
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
  }
  if (t_near > t_far || t_far < 0.0) return kInf;
  return std::max(t_near, 0.0);
}

void BoxSet::Finalize() {
  bounding_radius_m = 0.0;
  half_extents_m.setZero();
  for (size_t k = 0; k < centers.size(); ++k) {
    const Eigen::Vector3d far = centers[k].cwiseAbs() + halves[k];
    half_extents_m = half_extents_m.cwiseMax(far);
    bounding_radius_m = std::max(bounding_radius_m, far.norm());
  }
  origin_to_surface_m =
      std::max(0.0, SignedDistanceToBoxSet(*this, Eigen::Vector3d::Zero(), nullptr));
}

Eigen::Vector3d BoxSet::WorldHalfExtents(const Eigen::Matrix3d& rotation) const {
  const Eigen::Matrix3d abs = rotation.cwiseAbs();
  Eigen::Vector3d e = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < centers.size(); ++k) {
    e = e.cwiseMax((rotation * centers[k]).cwiseAbs() + abs * halves[k]);
  }
  return e;
}

double SignedDistanceToBoxSet(const BoxSet& set, const Eigen::Vector3d& p,
                              Eigen::Vector3d* nearest) {
  double best = kInf;
  size_t best_k = 0;
  for (size_t k = 0; k < set.centers.size(); ++k) {
    const Eigen::Vector3d excess = (p - set.centers[k]).cwiseAbs() - set.halves[k];
    // The outside part alone bounds the distance from below: skip boxes that cannot be nearer.
    const double outside2 = excess.cwiseMax(0.0).squaredNorm();
    if (best >= 0 && outside2 > best * best) continue;
    const double d = std::sqrt(outside2) + std::min(excess.maxCoeff(), 0.0);
    if (d < best) {
      best = d;
      best_k = k;
    }
  }
  if (nearest && best < kInf) {
    const Eigen::Vector3d q = p - set.centers[best_k];
    const Eigen::Vector3d& h = set.halves[best_k];
    Eigen::Vector3d local;
    const Eigen::Vector3d excess = q.cwiseAbs() - h;
    if ((excess.array() > 0).any()) {
      local = q.cwiseMax(-h).cwiseMin(h);
    } else {
      int axis;
      excess.maxCoeff(&axis);
      local = q;
      local[axis] = std::copysign(h[axis], q[axis]);
    }
    *nearest = set.centers[best_k] + local;
  }
  return best;
}

double RayHitBoxSet(const BoxSet& set, const Eigen::Vector3d& q0, const Eigen::Vector3d& e) {
  // A ray that misses the chunk's box (grown by 1 µm for rounding) misses every box in it.
  if (RayEntersLocalBox(set.half_extents_m.array() + 1e-6, q0, e) == kInf) return kInf;
  double best = kInf;
  for (size_t k = 0; k < set.centers.size(); ++k) {
    const Eigen::Vector3d q = q0 - set.centers[k];
    best = std::min(best, RayEntersLocalBox(set.halves[k], q, e));
    if (best == 0.0) return 0.0;
  }
  return best;
}

}  // namespace uavnav::geometry
