#pragma once
/**
 * @file
 * The navigation node's map and its tracked moving obstacles: what the flight stack's
 * PerceivedState points at (`map`) and lists (`tracks`), built from the scenario file and the
 * `obstacles` topic.
 */

#include <Eigen/Core>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/tracked_obstacle.h"
#include "uavnav/geometry/world.h"
#include "uavnav/ros/messages.h"

namespace uavnav::ros {

/** What an update did to the map. */
enum class MapChange {
  kNone,       ///< the map is unchanged
  kGrown,      ///< shape slots were appended (obstacle indices of earlier tracks are kept)
  kCompacted,  ///< rebuilt with the current tracks' shapes only (obstacle indices changed)
};

/**
 * The map (a World on the scenario's static obstacles and a pool of moving-obstacle shapes)
 * and the latest obstacle snapshot as tracks on it.
 *
 * A TrackedObstacle names its shape by an obstacle index of the map, one index per track (the
 * supervisor tells obstacles apart by it). A marker takes, in this order: the map's moving
 * obstacle named by its `text` when that one has the marker's shape (within 1 µm and 1e-6 in
 * the rotation; the shape is then the map's own); the slot its ns/id had in the last snapshot
 * when the shape is the same; a free slot of the same shape; or a new slot. Slot shapes are the
 * marker's rounded up to 1 cm (never smaller than reported) with the marker's orientation.
 * New slots grow the map (appended moving obstacles that are never posed: only tracks place
 * them); when more than max_slots would exist, the map is rebuilt with only the current
 * tracks' shapes. Not thread-safe.
 */
class TrackTable {
 public:
  /** One track of the latest snapshot. */
  struct Track {
    /** The shape's obstacle index in map(). */
    int obstacle = -1;
    /** The centre when measured, map frame, metres. */
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    /** The centre's velocity, m/s. */
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    /** When it was measured, seconds. */
    double stamp_s = 0.0;
    /** "<ns>#<id>" of its marker. */
    std::string key;
  };

  /**
   * @param base the static map and the known moving obstacles (a fixed scenario, e.g. a
   *   generator's layout); shared, never modified.
   * @param uav_radius_m the UAV sphere's radius, metres.
   * @param max_slots shape slots beyond the base's moving obstacles before the map is compacted.
   * @throws core::ConfigError for a null base, a negative radius or max_slots < 1.
   */
  TrackTable(std::shared_ptr<const geometry::Scenario> base, double uav_radius_m,
             int max_slots = 1000);

  /**
   * Replaces the tracks with the snapshot's (precondition: SnapshotProblem accepted it).
   * @return how the map changed (kNone when every marker found a slot).
   */
  MapChange Update(const ObstacleSnapshot& snapshot);

  /**
   * The tracks at time t_s in the map's index order: each centre moved on at its velocity from
   * its stamp to t_s, age = max(0, t_s − stamp).
   */
  void TracksAt(double t_s, std::vector<geometry::TrackedObstacle>* out) const;

  /** The map: static obstacles and every shape slot. Replaced by Update (kGrown, kCompacted). */
  const geometry::World& map() const { return *map_; }
  /** The base scenario. */
  const geometry::Scenario& base() const { return *base_; }
  /** The base scenario, shared. */
  const std::shared_ptr<const geometry::Scenario>& base_ptr() const { return base_; }
  /** The latest snapshot's tracks. */
  const std::vector<Track>& tracks() const { return tracks_; }
  /** Whether a snapshot has been accepted. */
  bool has_snapshot() const { return has_snapshot_; }
  /** SnapshotStamp of the latest snapshot, seconds. */
  double stamp_s() const { return stamp_s_; }
  /** Shape slots appended to the base's obstacles. */
  int num_extra_slots() const { return static_cast<int>(extra_.size()); }

 private:
  struct SlotShape {
    geometry::Shape shape;
    Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  };
  void Rebuild();
  int FindFreeSlot(const SlotShape& shape, const std::vector<bool>& used) const;

  std::shared_ptr<const geometry::Scenario> base_;
  double uav_radius_m_;
  int max_slots_;
  std::unique_ptr<geometry::World> map_;
  std::map<std::string, int> named_;  // base moving obstacles by name
  std::vector<SlotShape> extra_;      // appended slots, obstacle index base size + k
  std::vector<Track> tracks_;
  bool has_snapshot_ = false;
  double stamp_s_ = 0.0;
};

}  // namespace uavnav::ros
