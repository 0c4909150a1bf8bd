#pragma once
/**
 * @file
 * The immutable scenario: bounds, start, goal, obstacles, per-episode randomisation.
 */

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/map_file_spec.h"
#include "uavnav/geometry/shape.h"
#include "uavnav/geometry/trajectory.h"

namespace uavnav::geometry {

/** One obstacle: a shape with a fixed orientation, moving along a trajectory. */
struct Obstacle {
  /** Its name in the file (unique within a scenario). */
  std::string name;
  /** Shape and size, local frame. */
  Shape shape;
  /** Fixed orientation, local to world. */
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  /** The orientation as given: roll, pitch, yaw in degrees (rotation = RotationFromRpy of it). */
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();
  /** The motion of the shape centre (static: a fixed position). */
  Trajectory trajectory;
  /** True for entries of `dynamic_obstacles` (even with a static trajectory). */
  bool dynamic = false;
};

/** Per-episode randomisation (the `episode:` block). */
struct EpisodeConfig {
  /** How many of the dynamic pool are active in an episode; -1 means all of them. */
  int dynamic_count = -1;
  /** Phase offsets drawn uniformly over each trajectory's period (else the file's phases). */
  bool random_phase = false;
};

/** The clearance a given start or goal keeps from every obstacle (DESIGN §2), metres. */
inline constexpr double kMissionEndpointClearanceM = 4.0;

/**
 * A validated scenario (DESIGN §2). Immutable: the time-dependent state lives in World.
 * Obstacles are stored static first, then dynamic, each in file order.
 */
class Scenario {
 public:
  /**
   * Loads and validates a YAML scenario file.
   * @throws ConfigError naming the file, key path and value for any bad input (unreadable file,
   * unknown key, wrong type, missing field, non-positive size, NaN/Inf, unknown shape or
   * trajectory type, start/goal out of bounds or inside an obstacle).
   */
  static Scenario LoadFile(const std::string& path);
  /** Same as LoadFile for YAML text; `source` names it in error messages. */
  static Scenario FromYaml(const std::string& yaml_text, const std::string& source);

  /**
   * This scenario flying another mission (`--start x,y,z --goal x,y,z`, Python's start= and
   * goal=): the given endpoints replace the file's (an absent one stays). On a generator they
   * replace its mission and start/goal boxes before sampling, so that each layout is built
   * around the given mission (and must then lie in the smallest area the layout can draw).
   * Each given point must lie inside the bounds, at or above min_altitude, and keep
   * kMissionEndpointClearanceM (a generator: its constraints' endpoint_clearance) from every
   * obstacle of the file at all times (moving ones sampled over their period).
   * @throws ConfigError(source, start_key or goal_key, ...) naming the point and the reason.
   */
  Scenario WithMission(const std::optional<Eigen::Vector3d>& start,
                       const std::optional<Eigen::Vector3d>& goal,
                       const std::string& source = "command line",
                       const std::string& start_key = "--start",
                       const std::string& goal_key = "--goal") const;

  /** The file's `name` ("unnamed" when it has none). */
  const std::string& name() const { return name_; }
  /** Lower corner of the flight volume, metres. */
  const Eigen::Vector3d& bounds_min() const { return bounds_min_; }
  /** Upper corner of the flight volume, metres. */
  const Eigen::Vector3d& bounds_max() const { return bounds_max_; }
  /** Lowest altitude the UAV may fly at, metres. */
  double min_altitude() const { return min_altitude_; }
  /** Start position of the UAV, metres. */
  const Eigen::Vector3d& start() const { return start_; }
  /** Goal position, metres. */
  const Eigen::Vector3d& goal() const { return goal_; }
  /** All obstacles: static first, then dynamic. */
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  /** Number of static obstacles (the first entries of obstacles()). */
  int num_static() const { return num_static_; }
  /** Number of dynamic obstacles (the pool an episode's active subset is drawn from). */
  int num_dynamic() const { return static_cast<int>(obstacles_.size()) - num_static_; }
  /** Index in obstacles() of the j-th dynamic obstacle. */
  int dynamic_index(int j) const { return num_static_ + j; }
  /** The per-episode randomisation (the `episode:` block). */
  const EpisodeConfig& episode() const { return episode_; }
  /** Active dynamic obstacles per episode (resolves dynamic_count = -1). */
  int active_dynamic_count() const;
  /** The file it was loaded from (or the source name). */
  const std::string& source() const { return source_; }
  /**
   * The `layout:` generator section, or null for a fixed scenario. With a layout, obstacles()
   * holds only the file's fixed obstacles; SampleLayout / SampleEpisode add the generated ones.
   */
  const LayoutSpec* layout() const { return layout_.get(); }
  /** True when the scenario has a `layout:` section. */
  bool has_layout() const { return layout_ != nullptr; }
  /**
   * The `maps:` entries (map files, docs/map_files.md), in file order. Their obstacles are
   * static ones, after the file's `static_obstacles` (each entry's first_obstacle onwards).
   */
  const std::vector<ScenarioMapFile>& map_files() const { return map_files_; }

 private:
  Scenario() = default;
  friend class ScenarioParser;
  friend class LayoutBuilder;

  std::string name_;
  std::string source_;
  Eigen::Vector3d bounds_min_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d bounds_max_ = Eigen::Vector3d(60, 60, 30);
  double min_altitude_ = 0.5;
  Eigen::Vector3d start_ = Eigen::Vector3d(10, 10, 5);
  Eigen::Vector3d goal_ = Eigen::Vector3d(50, 50, 10);
  std::vector<Obstacle> obstacles_;
  int num_static_ = 0;
  EpisodeConfig episode_;
  std::shared_ptr<const LayoutSpec> layout_;
  std::vector<ScenarioMapFile> map_files_;
};

}  // namespace uavnav::geometry
