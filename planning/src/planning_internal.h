#pragma once
/** @file Internals shared by the planning sources (not installed). */

#include <Eigen/Core>
#include <vector>

#include "uavnav/core/demand.h"
#include "uavnav/geometry/aabb_tree.h"
#include "uavnav/geometry/world.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::planning {

/** Extra clearance a planned state must have beyond the safety distance, metres. */
inline constexpr double kValidityMarginM = 0.002;

/**
 * Clearance of the UAV sphere to a World's static obstacles plus some spheres. Holds pointers:
 * the world and lists must outlive it. Thread-safe (const World queries only).
 *
 * The static obstacles are reached through World's spatial index (World::ForEachStaticWithin,
 * ForEachStaticNearSegment, MinStaticClearance; every one of them with the index off), the
 * spheres through a hierarchy of their own when asked for (index_spheres, with at least
 * kSphereIndexMin of them and the world indexed): what they rule out clears the required
 * distance for sure, so every answer is the one of checking every obstacle.
 */
class ClearanceField {
 public:
  /** Fewer spheres than this are checked one by one. */
  static constexpr size_t kSphereIndexMin = 16;

  /**
   * @param index_spheres build a hierarchy over the spheres (worth it for many queries, e.g.
   *   a planner's run; a single query does better without).
   */
  ClearanceField(const geometry::World* world, double uav_radius_m,
                 const std::vector<SphereObstacle>* frozen,
                 const std::vector<SphereObstacle>* extra, bool index_spheres = false);
  /** Smallest surface-to-surface clearance at p, metres (+inf with no obstacles). */
  double Clearance(const Eigen::Vector3d& p) const;
  /**
   * Clearance(p) >= required_m, answered with exact queries only for the static obstacles whose
   * lower bounds (World::ClearanceLowerBound, then TightClearanceLowerBound) are below
   * required_m (the validity check: most samples are far from most obstacles).
   */
  bool ClearanceAtLeast(const Eigen::Vector3d& p, double required_m) const;

  /**
   * The obstacles that can matter along the segment a-b: those whose bounding sphere comes
   * closer than required_m (plus 1e-9 m for rounding) to some point of it and whose box is not
   * ruled out by the index. Every other obstacle clears required_m at every point of the
   * segment, so ClearanceAtLeast(p, required_m, *near) at a point p of the segment answers as
   * ClearanceAtLeast(p, required_m). Ascending (the spheres first). Reuses *near.
   */
  void NearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double required_m,
                   std::vector<int>* near) const;
  /**
   * As ClearanceAtLeast(p, required_m), over the obstacles in `near` only (indices from
   * NearSegment: the spheres first, then the static obstacles).
   */
  bool ClearanceAtLeast(const Eigen::Vector3d& p, double required_m,
                        const std::vector<int>& near) const;

  /** An obstacle of NearSegment's list and the states of a motion that it can reach. */
  struct Reach {
    int index;        // into NearSegment's numbering (spheres first, then static obstacles)
    int first_state;  // the states j in [first_state, last_state] of 1..n
    int last_state;
  };
  /**
   * For a motion a→b checked at the states j = 1..n (the points a + (j/n)(b − a), up to the
   * rounding of their interpolation), the obstacles of `near` with the states each can reach:
   * where the segment passes within its bounding sphere grown by required_m, the UAV radius and
   * 1 µm, widened by a state either side; sorted by first_state, those that reach none left out.
   * Every state outside an obstacle's range clears it by more than required_m. Reuses *out.
   */
  void StateReaches(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double required_m, int n,
                    const std::vector<int>& near, std::vector<Reach>* out) const;
  /**
   * The first j in 1..n for which ClearanceAtLeast(state(j), required_m) is false, 0 when there
   * is none: each state asks only the obstacles whose Reach holds it, and states that no
   * obstacle reaches are passed without calling state(j). `active` is scratch (reused).
   */
  template <class State>
  int FirstFailingState(int n, double required_m, const std::vector<Reach>& reaches,
                        std::vector<int>* active, State&& state) const {
    active->clear();
    size_t next = 0;
    for (int j = 1; j <= n; ++j) {
      while (next < reaches.size() && reaches[next].first_state <= j) {
        active->push_back(static_cast<int>(next++));
      }
      for (size_t k = 0; k < active->size();) {
        if (reaches[(*active)[k]].last_state < j) {
          (*active)[k] = active->back();
          active->pop_back();
        } else {
          ++k;
        }
      }
      if (active->empty()) {
        if (next == reaches.size()) return 0;  // no obstacle reaches the rest
        j = reaches[next].first_state - 1;     // on to the next one that reaches a state
        continue;
      }
      const Eigen::Vector3d p = state(j);
      for (int k : *active) {
        if (!ObstacleClears(reaches[k].index, p, required_m)) return j;
      }
    }
    return 0;
  }

 private:
  /** Whether obstacle `index` (NearSegment's numbering) keeps required_m of clearance at p. */
  bool ObstacleClears(int index, const Eigen::Vector3d& p, double required_m) const;
  /** False when static obstacle i's clearance at p is below required_m (bounds, then exact). */
  bool StaticClears(int i, const Eigen::Vector3d& p, double required_m) const;
  /** The clearance from p to sphere k, metres. */
  double SphereClearance(size_t k, const Eigen::Vector3d& p) const {
    return (p - spheres_[k].center).norm() - spheres_[k].radius_m - uav_radius_m_;
  }

  const geometry::World* world_;
  double uav_radius_m_;
  std::vector<SphereObstacle> spheres_;
  geometry::AabbTree sphere_index_;  // over spheres_ (ids: positions), when built
  bool spheres_indexed_ = false;
};

}  // namespace uavnav::planning
