#pragma once
/**
 * @file
 * Settings of the navigation MDP (DESIGN §3), from configs/env/{paper,hybrid}.yaml.
 */

#include <Eigen/Core>
#include <map>
#include <string>

#include "uavnav/core/enum_names.h"
#include "uavnav/hybrid/disturbances.h"

namespace uavnav::hybrid {

/** Which MDP variant: the only place where the two differ is below the safety distance. */
enum class Profile {
  /** The paper's MDP: clearance < safety distance is a collision (−20, episode ends). */
  kPaper,
  /** Safety distance is a soft boundary (−20 per step, a violation); contact ends the episode. */
  kHybrid,
};

/** Observation layout (DESIGN §3). */
enum class ObservationType {
  /** 15 dims: position, velocity, vectors to the 3 nearest obstacles (paper §3.3). */
  kPaper15,
  /** 27 dims: paper15 + goal vector + the 3 obstacles' velocities relative to the UAV. */
  kExtended27,
  /**
   * 61 dims, for layouts the policy never saw: extended27's layout over the 3 nearest MOVING
   * obstacles, then 34 ray-cast ranges to the static obstacles and the flight volume's walls
   * (UavNavEnv::RayDirections, scaled by ray_range).
   */
  kRays,
  /**
   * 59 dims that read no absolute position and no bounds size, for missions and areas of any
   * kind (DESIGN §9), in the goal-aligned horizontal frame (every vector and ray turned about z
   * so that the goal lies along +x; the action is read in that frame too): velocity, the goal
   * as a unit direction and a squashed distance d / (d + 10 m), the 3 nearest moving obstacles
   * (vectors and relative velocities), and the rays of `rays`, turned.
   */
  kEgocentric,
  /** kEgocentric in the world frame (vectors, rays and the action not turned). */
  kEgocentricWorld,
};

/**
 * How the approach bands of R2 are paid (Eq. (9): Φ(d) = 10·max(0, 3 − d) + 20·max(0, 2 − d)).
 */
enum class GoalReward {
  /** Φ(d) every step, as the paper (and DESIGN §3) has it. */
  kPerStep,
  /**
   * Φ(d) − Φ(d_prev): potential-based shaping (Ng et al. 1999), which keeps the optimal policy.
   * Measured reason: with kPerStep, SAC learns to circle the goal at 1 m < d < 2 m, where the
   * bands pay up to 40 per step without ending the episode (returns ~1750 in 500-step
   * timeouts against ~270 for a success; docs/training.md).
   */
  kDifference,
};

/** The profile names of files and flags: "paper", "hybrid". */
const core::EnumNames<Profile>& ProfileNames();
/** The goal reward names: "per_step", "difference". */
const core::EnumNames<GoalReward>& GoalRewardNames();
/** The observation names: "paper15", "extended27", "rays", "egocentric", "egocentric_world". */
const core::EnumNames<ObservationType>& ObservationTypeNames();

/** "paper" or "hybrid". */
std::string ToString(Profile profile);
/** "per_step" or "difference". */
std::string ToString(GoalReward goal_reward);
/** Parses "per_step" / "difference". @throws std::invalid_argument for anything else. */
GoalReward ParseGoalReward(const std::string& text);
/** "paper15", "extended27" or "rays". */
std::string ToString(ObservationType type);
/** Whether an observation holds the range rays (rays, egocentric, egocentric_world). */
inline bool ReadsRays(ObservationType type) {
  return type == ObservationType::kRays || type == ObservationType::kEgocentric ||
         type == ObservationType::kEgocentricWorld;
}
/** Parses "paper" / "hybrid". @throws std::invalid_argument for anything else. */
Profile ParseProfile(const std::string& text);
/** Parses "paper15" / "extended27" / "rays". @throws std::invalid_argument for anything else. */
ObservationType ParseObservationType(const std::string& text);

/**
 * Every setting of UavNavEnv, with the DESIGN §3 values as defaults. The YAML keys of
 * configs/env/ files are the field names without their unit suffix (`uav_radius` for
 * uav_radius_m, `max_accel` for max_accel_mps2). SI units: metres, seconds, m/s, m/s².
 * Rewards are in the paper's reward units (Eq. (8)–(12) of paper §3.5).
 */
struct EnvConfig {
  /** MDP variant: `paper` or `hybrid` (default). */
  Profile profile = Profile::kHybrid;
  /** Physics step, seconds: kinematics, clearance, collision tests and the supervisor run at it. */
  double dt = 0.1;
  /**
   * Decision interval in physics steps: each action is held for this many dt (the paper gives no
   * step duration; measured: its SAC learns with 0.5 s decisions, not with 0.1 s,
   * docs/training.md).
   */
  int action_repeat = 1;
  /** Decisions (env steps) per episode before truncation (a timeout); see time_budget_factor. */
  int max_steps = 500;
  /**
   * 0 (the default): every episode has max_steps decisions. > 0: an episode's time budget
   * follows its mission — max(max_steps, ⌈factor · T / (dt · action_repeat)⌉) decisions, T the
   * least time of its straight start–goal line at the policy's speed limits (the larger of the
   * horizontal distance over max_horizontal_speed and the climb or descent over its vertical
   * limit), so that a 1 km mission is not cut off at 250 s (EpisodeMaxSteps).
   */
  double time_budget_factor = 0.0;
  /** Radius of the UAV sphere used for clearances, metres. */
  double uav_radius_m = 0.3;
  /** Safety distance: clearance below it is a collision (paper) or a violation (hybrid), metres. */
  double safety_distance_m = 2.0;
  /** Upper end of the caution band [safety_distance, caution_distance) where R3 = −2/c, metres. */
  double caution_distance_m = 3.5;
  /** R3 below the safety distance: per step (hybrid) or once, ending the episode (paper). */
  double safety_penalty = -20.0;
  /** R3 at contact, clearance ≤ 0, ending the episode (hybrid profile only). */
  double contact_penalty = -200.0;
  /** Goal distance (UAV centre to goal) below which the episode is a success, metres. */
  double success_radius_m = 1.0;
  /** Reward added on success. */
  double success_bonus = 200.0;
  /** How R2's approach bands are paid (the paper: every step). */
  GoalReward goal_reward = GoalReward::kPerStep;
  /** Hover window: number of previous positions compared with the current one (R4). */
  int hover_window = 20;
  /** R4 applies when the UAV moved less than this from each of the window's positions, metres. */
  double hover_displacement_m = 0.1;
  /** R4, the hovering penalty per step. */
  double hover_penalty = -10.0;
  /** Observation layout: `paper15` (default), `extended27`, `rays`, `egocentric(_world)`. */
  ObservationType observation = ObservationType::kPaper15;
  /** Obstacle vectors in the observation are divided by this, metres. */
  double sensing_range_m = 10.0;
  /**
   * `rays` observation only: the range sensor's reach, metres; each ray reads range / ray_range
   * (1 = nothing within reach).
   */
  double ray_range_m = 15.0;
  /** Policy's per-axis horizontal speed limit: vx, vy = max_horizontal_speed · a, m/s. */
  double max_horizontal_speed_mps = 1.5;
  /** Policy's vertical speed at a_z = −1, m/s (<= 0; 0: the paper allows no descent). */
  double min_vertical_speed_mps = 0.0;
  /** Policy's vertical speed at a_z = +1, m/s (> 0). */
  double max_vertical_speed_mps = 1.5;
  /** Policy's per-axis acceleration limit, m/s². */
  double max_accel_mps2 = 4.0;
  /**
   * Per-axis speed limit of the emergency maneuvers ("thrust reinforcement"), m/s; the speed the
   * safety supervisor flies them at. This config is its one owner (emergency_limits()).
   */
  double emergency_speed_mps = 2.5;
  /** Per-axis acceleration limit of the emergency maneuvers, m/s². */
  double emergency_accel_mps2 = 8.0;
  /**
   * Sensing noise, track loss, latency, vehicle lag, wind and obstacle speed (DESIGN §12), the
   * `disturbances:` map; all off by default.
   */
  DisturbanceConfig disturbances;

  /**
   * Checks every field (finite, in range, min_vertical_speed ≤ 0 < max_vertical_speed,
   * safety ≤ caution, penalties ≤ 0).
   * @param source names the origin (file) in the error message.
   * @throws geometry::ConfigError "<source>: <field>: <what>, got <value>" for the first bad field.
   */
  void Validate(const std::string& source = "EnvConfig") const;
};

/**
 * Loads an EnvConfig from a YAML file: a map whose keys are EnvConfig field names; absent keys
 * keep their defaults. The result is validated.
 * @throws geometry::ConfigError naming the file, the key and the bad value for an unreadable
 * file, invalid YAML, a non-map document, an unknown key, a value of the wrong type, or a value
 * out of range.
 */
EnvConfig LoadEnvConfig(const std::string& path);

/**
 * The values of configs/env/hybrid.yaml (EnvConfig's defaults with goal_reward difference): the
 * env `uavnav eval` flies without --env, from any working directory (a test keeps the file and
 * these values equal).
 */
EnvConfig BuiltInHybridEnvConfig();

/**
 * The decisions an episode from `start` to `goal` may take before its timeout: max_steps, or
 * with time_budget_factor > 0 the budget that follows the mission (EnvConfig::time_budget_factor).
 */
int EpisodeMaxSteps(const EnvConfig& config, const Eigen::Vector3d& start,
                    const Eigen::Vector3d& goal);

/** Same as LoadEnvConfig for YAML text; `source` names it in error messages. */
EnvConfig EnvConfigFromYaml(const std::string& yaml_text, const std::string& source);

/**
 * Every field of `config` as YAML key → value text (numbers with 17 significant digits, enums
 * by name), in key order. Fields join it by being readable from YAML, so it covers the whole
 * config: shards fingerprint the env with it (hybrid/shard.h).
 */
std::map<std::string, std::string> FieldValues(const EnvConfig& config);

}  // namespace uavnav::hybrid
