#pragma once
/**
 * @file
 * Settings of the safety supervisor (DESIGN §6), from configs/supervisor.yaml.
 */

#include <map>
#include <string>

#include "uavnav/core/enum_names.h"

namespace uavnav::hybrid {

/** How the supervisor predicts obstacle motion over its horizon. */
enum class PredictionMode {
  /** Constant velocity from the obstacle's observed position and velocity (deployable). */
  kConstantVelocity,
  /** The true trajectories (an upper bound for analysis; not available to a real UAV). */
  kOracle,
};

/** What the supervisor decides on when the env's disturbances make the UAV estimate (DESIGN §12). */
enum class SupervisorView {
  /**
   * The estimate the policy reads too (UavNavEnv::perception()), compensated for its latency,
   * with lost tracks coasting at their last velocity, and its trigger and predictions inflated
   * by the uncertainty it is told (the level's σ, the velocity lag): what a real supervisor has.
   */
  kEstimate,
  /** The true state whatever the disturbances (an oracle, for analysis). */
  kTruth,
};

/** The view names of files: "estimate", "truth". */
const core::EnumNames<SupervisorView>& SupervisorViewNames();

/** The prediction names of files: "constant_velocity", "oracle". */
const core::EnumNames<PredictionMode>& PredictionModeNames();
/** "constant_velocity" or "oracle". */
std::string ToString(PredictionMode mode);

/**
 * Every setting of SafetySupervisor. YAML keys are the field names without the unit suffix.
 * The maneuvers' speed and acceleration limits are the env's (EnvConfig::emergency_speed_mps,
 * emergency_accel_mps2): one owner, so a supervisor file naming them is refused.
 */
struct SupervisorConfig {
  /** Takes over below trigger_ratio × the env's safety distance (paper: 80 % of 2 m). */
  double trigger_ratio = 0.8;
  /** Maneuver prediction horizon, seconds. */
  double horizon_s = 1.0;
  /** How obstacles are extrapolated over the horizon. */
  PredictionMode prediction = PredictionMode::kConstantVelocity;
  /** Obstacles with a current clearance above this are ignored in predictions, metres. */
  double prediction_range_m = 12.0;
  /** Weight of the retreat direction blended into the turn, dive and climb maneuvers. */
  double retreat_blend = 0.5;
  /** With sensing disturbances: decide on the estimate (default) or on the truth. */
  SupervisorView view = SupervisorView::kEstimate;

  /**
   * @throws geometry::ConfigError "<source>: <field>: <what>, got <value>" for the first bad
   * field (non-finite, trigger_ratio outside (0, 1], horizon_s ≤ 0, prediction_range ≤ 0, ...).
   */
  void Validate(const std::string& source = "SupervisorConfig") const;
};

/**
 * Loads a SupervisorConfig from YAML (absent keys keep their defaults), validated.
 * @throws geometry::ConfigError naming the file, key and value (unreadable file, bad YAML,
 * unknown key, wrong type, out of range).
 */
SupervisorConfig LoadSupervisorConfig(const std::string& path);
/** Same for YAML text; `source` names it in errors. */
SupervisorConfig SupervisorConfigFromYaml(const std::string& yaml_text, const std::string& source);

/** Every field of `config` as YAML key → value text, in key order (see the EnvConfig one). */
std::map<std::string, std::string> FieldValues(const SupervisorConfig& config);

}  // namespace uavnav::hybrid
