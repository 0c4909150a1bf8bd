#pragma once
/**
 * @file
 * Episode recordings (DESIGN §10): what `uavnav eval|bench --record...` writes and
 * `uavnav view` shows. A recording holds the scenario's geometry, the reference path and, per
 * episode, one entry per env step (decision): time, UAV position and velocity, clearance, the
 * supervisor's trigger and maneuver, and the positions of the active moving obstacles.
 *
 * On disk it is JSON, versioned (`"format": "uavnav-recording", "version": 1`), lengths in
 * integer millimetres, times in integer milliseconds (docs/viewer.md has the schema).
 * Everything loaded is therefore rounded to 1 mm / 1 ms; writing a loaded recording again gives
 * the same text.
 */

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/episode_info.h"
#include "uavnav/hybrid/safety_supervisor.h"
#include "uavnav/planning/path.h"

namespace uavnav::experiments {

/** The recording format version this build writes and reads. */
inline constexpr int kRecordingVersion = 1;
/** The value of the top-level "format" key. */
inline constexpr const char* kRecordingFormat = "uavnav-recording";

/** One obstacle of the recorded scenario, as the viewer draws it. */
struct RecordedObstacle {
  /** The obstacle's name in the scenario. */
  std::string name;
  /** Shape and size, local frame. */
  geometry::Shape shape;
  /** Fixed orientation, local to world (a cylinder's axis is the local z). */
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  /** An entry of the scenario's dynamic pool (its position is then recorded per step). */
  bool dynamic = false;
  /** Trajectory kind ("static", "circular", ...). */
  std::string trajectory;
  /** Centre at t = 0 with the file's phase, metres (the position of a static obstacle). */
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /** Period of the motion, seconds (0 for static). */
  double period_s = 0.0;
  /** The closed path of the centre over one period (at most 120 s), 64 samples; static: empty. */
  std::vector<Eigen::Vector3d> path_m;
};

/** One recorded env step (decision); step 0 is the state after Reset. */
struct RecordedStep {
  /** The env's simulated time, seconds. */
  double time_s = 0.0;
  /** The UAV's position, metres. */
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  /** The UAV's velocity, m/s. */
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  /** Minimum clearance after the step, metres (+inf with no active obstacle). */
  double clearance_m = 0.0;
  /** Why the supervisor flew this step; kNone: the controller's action was flown. */
  hybrid::Trigger trigger = hybrid::Trigger::kNone;
  /** The maneuver flown (meaningful when trigger != kNone). */
  hybrid::Maneuver maneuver = hybrid::Maneuver::kTilt;
  /** Centres of the episode's moving obstacles, in EpisodeRecording::moving_obstacles order. */
  std::vector<Eigen::Vector3d> obstacle_positions_m;
};

/** One recorded episode. */
struct EpisodeRecording {
  /** Method name, e.g. "hybrid/sac+supervisor". */
  std::string method;
  /** The episode seed (env.Reset(seed)). */
  uint64_t seed = 0;
  /** How the episode ended. */
  hybrid::Outcome outcome = hybrid::Outcome::kRunning;
  /** The episode's return (sum of rewards). */
  double episode_return = 0.0;
  /** Indices into Recording::obstacles of the active moving obstacles, ascending. */
  std::vector<int> moving_obstacles;
  /** Step 0 (after Reset), then one entry per env step. */
  std::vector<RecordedStep> steps;
};

/** A whole recording: scenario, reference path, episodes (any methods, any seeds). */
struct Recording {
  /** The format version (kRecordingVersion). */
  int version = kRecordingVersion;
  /** The scenario's name. */
  std::string scenario_name;
  /** Lower corner of the flight volume, metres. */
  Eigen::Vector3d bounds_min_m = Eigen::Vector3d::Zero();
  /** Upper corner of the flight volume, metres. */
  Eigen::Vector3d bounds_max_m = Eigen::Vector3d::Zero();
  /** Lowest altitude the UAV may fly at, metres. */
  double min_altitude_m = 0.0;
  /** Start position, metres. */
  Eigen::Vector3d start_m = Eigen::Vector3d::Zero();
  /** Goal position, metres. */
  Eigen::Vector3d goal_m = Eigen::Vector3d::Zero();
  /** The env's UAV sphere radius, metres. */
  double uav_radius_m = 0.0;
  /** The env's safety distance, metres. */
  double safety_distance_m = 0.0;
  /** The env's success radius around the goal, metres. */
  double success_radius_m = 0.0;
  /** All obstacles of the scenario: static first, then the dynamic pool. */
  std::vector<RecordedObstacle> obstacles;
  /** The RRT* reference path, start first; empty when it was not computed. */
  planning::Path reference_path_m;
  /** The recorded episodes, in recording order. */
  std::vector<EpisodeRecording> episodes;
};

/**
 * The scenario part of a recording (geometry, start/goal, env radii) with no episodes.
 * @param scenario the scenario (or layout) flown.
 * @param env the env config whose radii are recorded.
 * @param reference the reference path, or empty.
 */
Recording MakeRecording(const geometry::Scenario& scenario, const hybrid::EnvConfig& env,
                        const planning::Path& reference);

/**
 * Records one episode step by step. Begin after env.Reset, Record after every env step, Finish
 * once the episode ended. One per thread; not thread-safe.
 */
class EpisodeRecorder {
 public:
  /** Starts a new episode with the env's state after Reset(seed) as step 0. */
  void Begin(const hybrid::UavNavEnv& env, uint64_t seed);
  /**
   * Appends the env's state after a step; `decision` is the supervisor's decision for it, or
   * null when no supervisor runs.
   */
  void Record(const hybrid::UavNavEnv& env, const hybrid::SupervisorDecision* decision);
  /** The episode so far, with the env's outcome and return; the recorder is left empty. */
  EpisodeRecording Finish(const hybrid::UavNavEnv& env);

 private:
  void Append(const hybrid::UavNavEnv& env, const hybrid::SupervisorDecision* decision);
  EpisodeRecording episode_;
};

/** The recording as JSON (the schema in docs/viewer.md), in millimetres and milliseconds. */
nlohmann::ordered_json ToJson(const Recording& recording);

/**
 * Reads a recording from JSON.
 * @param json a parsed recording (ToJson's form).
 * @param source names the file in error messages.
 * @throws geometry::ConfigError "<source>: <key>: <problem>" for a wrong format or version, a
 * missing or mistyped key, or arrays of inconsistent lengths.
 */
Recording RecordingFromJson(const nlohmann::json& json, const std::string& source);

/**
 * Loads a recording file.
 * @throws geometry::ConfigError naming the file when it cannot be read, is not JSON, or is not
 * a valid recording (RecordingFromJson).
 */
Recording LoadRecording(const std::string& path);

/**
 * Writes the recording (compact JSON) atomically to `path`.
 * @throws geometry::ConfigError when the file cannot be written.
 */
void SaveRecording(const Recording& recording, const std::string& path);

}  // namespace uavnav::experiments
