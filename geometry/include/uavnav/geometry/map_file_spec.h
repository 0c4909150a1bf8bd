#pragma once
/**
 * @file
 * A scenario's map file entries (`maps:`): which file, its pose and scale, and what was loaded
 * from it (map_file.h loads them).
 */

#include <Eigen/Core>
#include <string>

namespace uavnav::geometry {

/** What a map file holds. */
enum class MapFileKind { kOctomap, kMesh };

/** "octomap" or "mesh". */
std::string ToString(MapFileKind kind);

/** One entry of a scenario's `maps:` list: which file, and where it goes. */
struct MapFileSpec {
  /** The file as the scenario names it. */
  std::string file;
  /** The path it is read from (relative names: from the scenario file's folder). */
  std::string path;
  /** Prefix of its obstacles' names (`<name>_v<k>` voxel chunks, `<name>_m<k>` mesh chunks). */
  std::string name = "map";
  /** Where the file's origin goes, world frame, metres. */
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /** Its orientation as given: roll, pitch, yaw in degrees (R = Rz·Ry·Rx, as obstacles'). */
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  /** Scale along the file's x, y, z, applied before the rotation (> 0). */
  Eigen::Vector3d scale = Eigen::Vector3d::Ones();
  /** OctoMap only: occupancy probability above which a leaf is occupied (the file's tree
   * default, 0.5, when not given). Unknown space is free. */
  double occupancy_threshold = 0.5;
  /** OctoMap only: drop occupied voxels none of whose 26 neighbours is occupied (a scan's
   * speckle, as octomap_server's filter_speckles); off: every occupied voxel is kept. */
  bool drop_isolated_voxels = false;
  /** OctoMap only: most merged boxes in one chunk obstacle. */
  int max_boxes_per_chunk = 64;
  /** Meshes only: most triangles in one chunk obstacle. */
  int max_triangles_per_chunk = 128;
};

/** What was loaded, for `uavnav scene` and the docs' figures. */
struct MapFileSummary {
  /** The file as the scenario names it. */
  std::string file;
  /** Its kind. */
  MapFileKind kind = MapFileKind::kOctomap;
  /** OctoMap: occupied voxels at the finest resolution (a coarse leaf counts all it covers). */
  long long voxels = 0;
  /** OctoMap: occupied leaves of the (pruned) tree as stored. */
  long long leaves = 0;
  /** OctoMap: occupied voxels dropped as isolated (MapFileSpec::drop_isolated_voxels). */
  long long dropped_voxels = 0;
  /** OctoMap: disjoint boxes the voxels were merged into (the chunks hold them). */
  long long boxes = 0;
  /** OctoMap: the tree's resolution, metres (before scaling). */
  double resolution_m = 0.0;
  /** Mesh: triangles kept (degenerate and non-finite ones dropped). */
  long long triangles = 0;
  /** Mesh: vertices. */
  long long vertices = 0;
  /** Obstacles made from it (box-set or mesh chunks). */
  int obstacles = 0;
  /** World-frame box around its obstacles, metres (pose and scale applied). */
  Eigen::Vector3d bounds_min_m = Eigen::Vector3d::Zero();
  /** Its upper corner, metres. */
  Eigen::Vector3d bounds_max_m = Eigen::Vector3d::Zero();
  /** Wall time to read and convert it, seconds. */
  double load_seconds = 0.0;
};

/** One loaded entry of a scenario's `maps:` list. */
struct ScenarioMapFile {
  /** The entry as given. */
  MapFileSpec spec;
  /** What was loaded. */
  MapFileSummary summary;
  /** Index in Scenario::obstacles() of its first obstacle (summary.obstacles follow it). */
  int first_obstacle = 0;
};

}  // namespace uavnav::geometry
