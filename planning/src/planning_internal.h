#pragma once
/** @file Internals shared by the planning sources (not installed). */

#include <Eigen/Core>
#include <vector>

#include "uavnav/core/demand.h"
#include "uavnav/geometry/world.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::planning {

/** Extra clearance a planned state must have beyond the safety distance, metres. */
inline constexpr double kValidityMarginM = 0.002;

/**
 * Clearance of the UAV sphere to a World's static obstacles plus some spheres. Holds pointers:
 * the world and lists must outlive it. Thread-safe (const World queries only).
 */
class ClearanceField {
 public:
  ClearanceField(const geometry::World* world, double uav_radius_m,
                 const std::vector<SphereObstacle>* frozen,
                 const std::vector<SphereObstacle>* extra);
  /** Smallest surface-to-surface clearance at p, metres (+inf with no obstacles). */
  double Clearance(const Eigen::Vector3d& p) const;
  /**
   * Clearance(p) >= required_m, answered with exact queries only for the static obstacles whose
   * bounding sphere and bounding capsule (about a cylinder's axis, a box's longest edge) are
   * both closer than required_m (the validity check: most samples are far from most obstacles).
   */
  bool ClearanceAtLeast(const Eigen::Vector3d& p, double required_m) const;

  /**
   * The obstacles that can matter along the segment a-b: those whose bounding sphere comes
   * closer than required_m (plus 1e-9 m for rounding) to some point of it. Every other obstacle
   * clears required_m at every point of the segment, so ClearanceAtLeast(p, required_m, *near)
   * at a point p of the segment answers as ClearanceAtLeast(p, required_m). Reuses *near.
   */
  void NearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double required_m,
                   std::vector<int>* near) const;
  /**
   * As ClearanceAtLeast(p, required_m), over the obstacles in `near` only (indices from
   * NearSegment: the spheres first, then the static obstacles).
   */
  bool ClearanceAtLeast(const Eigen::Vector3d& p, double required_m,
                        const std::vector<int>& near) const;

 private:
  /** Bounds of a static obstacle: its bounding sphere and a capsule that contains it. */
  struct StaticBound {
    Eigen::Vector3d center;
    double bounding_radius_m = 0.0;
    Eigen::Vector3d axis_start, axis_end;  // the capsule's axis segment
    double capsule_radius_m = 0.0;
  };
  /** True when a bound alone shows that static obstacle i clears required_m at p. */
  bool StaticBoundAtLeast(int i, const Eigen::Vector3d& p, double required_m) const;

  const geometry::World* world_;
  std::vector<StaticBound> statics_;
  double uav_radius_m_;
  std::vector<SphereObstacle> spheres_;
};

}  // namespace uavnav::planning
