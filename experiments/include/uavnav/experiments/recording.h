#pragma once
/**
 * @file
 * Episode recordings (DESIGN §10): what `uavnav eval|bench --record...` writes and
 * `uavnav view` shows. A recording holds the scenario's geometry, the reference path and, per
 * episode, one entry per env step (decision): time, UAV position and velocity, clearance, the
 * supervisor's trigger and maneuver, and the positions of the active moving obstacles. An
 * episode flown in another scene than the recording's scenario (a generator's layout, a bench
 * method's own mission) carries that scene.
 *
 * On disk it is JSON, versioned (`"format": "uavnav-recording", "version": 1` or 2), lengths in
 * integer millimetres, times in integer milliseconds (docs/viewer.md has the schema). Version 2
 * adds the episodes' own scenes (`"scenes"`, each episode's `"scene"` index) and references
 * (each episode's `"reference_path"`); a recording whose episodes all flew its scenario with its
 * reference is written as version 1, as before scenes existed. Everything
 * loaded is rounded to 1 mm / 1 ms; writing a loaded recording again gives the same text.
 */

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/episode_info.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/planning/path.h"

namespace uavnav::experiments {

/** The newest recording format version this build writes and reads (2: episodes' own scenes). */
inline constexpr int kRecordingVersion = 2;
/** The oldest version this build reads (1: every episode flew the recording's scenario). */
inline constexpr int kRecordingOldestVersion = 1;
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

/**
 * The geometry an episode was flown in: a scenario file, a generator's layout or a scenario
 * with another mission.
 */
struct RecordedScene {
  /** The scenario's name (a layout's: "<file name>[<layout index>]"). */
  std::string name;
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
  /** All obstacles of the scene: static first, then the dynamic pool. */
  std::vector<RecordedObstacle> obstacles;
};

/** A scenario (or layout) as a recording holds it: 64 samples of every moving obstacle's path. */
RecordedScene RecordScene(const geometry::Scenario& scenario);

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
  /**
   * The scene flown, or null: the recording's scenario. One equal (as written, in millimetres)
   * to the recording's scenario is that scenario too; ToJson writes only the others.
   */
  std::shared_ptr<const RecordedScene> scene;
  /**
   * The RRT* reference of the episode's own layout (or mission), in its method's envelope, when
   * the evaluation planned one per layout (EvaluationConfig::reference_per_layout); empty: the
   * recording's reference_path_m (if the episode flew the recording's scenario).
   */
  planning::Path reference_path_m;
  /** Indices into the obstacles of the episode's scene of its active moving ones, ascending. */
  std::vector<int> moving_obstacles;
  /** Step 0 (after Reset), then one entry per env step. */
  std::vector<RecordedStep> steps;
};

/** A whole recording: scenario, reference path, episodes (any methods, any seeds, any scenes). */
struct Recording {
  /**
   * The format version it was read from (kRecordingVersion when made here). ToJson writes the
   * oldest version that holds it: 1 unless an episode has its own scene or reference.
   */
  int version = kRecordingVersion;
  /**
   * The build that recorded it (core::VersionString(), set by MakeRecording); empty when read
   * from a file written before recordings carried it (the field `uavnav_version` is optional).
   */
  std::string uavnav_version;
  /** The scenario (for a generator, the file's base scenario; episodes carry their layouts). */
  RecordedScene scenario;
  /** The env's UAV sphere radius, metres. */
  double uav_radius_m = 0.0;
  /** The env's safety distance, metres. */
  double safety_distance_m = 0.0;
  /** The env's success radius around the goal, metres. */
  double success_radius_m = 0.0;
  /** The RRT* reference path of `scenario`, start first; empty when it was not computed. */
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
 * Records one episode step by step, with the scene the env flies (EpisodeRecording::scene).
 * Begin after env.Reset, Record after every env step, Finish once the episode ended. One per
 * thread; not thread-safe.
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
  // The scene of the last episode, kept while the env flies the same scenario (a layout's seeds).
  std::shared_ptr<const geometry::Scenario> scene_source_;
  std::shared_ptr<const RecordedScene> scene_;
};

/**
 * The recording as JSON (the schema in docs/viewer.md), in millimetres and milliseconds: version
 * 1 when every episode flew the recording's scenario and has no reference of its own, else
 * version 2 with each distinct other scene once under "scenes" (in order of first use), each
 * episode's index into it (-1: the recording's scenario) and its own reference path.
 */
nlohmann::ordered_json ToJson(const Recording& recording);

/**
 * Reads a recording from JSON.
 * @param json a parsed recording (ToJson's form).
 * @param source names the file in error messages.
 * Reads versions kRecordingOldestVersion to kRecordingVersion.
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
