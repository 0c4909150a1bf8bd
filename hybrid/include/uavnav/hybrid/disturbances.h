#pragma once
/**
 * @file
 * Outside the perfect simulator (DESIGN §12): sensing noise, track loss, latency, a lagging
 * vehicle, wind and faster obstacles, as an env config's `disturbances:` block.
 */

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "uavnav/core/random.h"

namespace YAML {
class Node;
}

namespace uavnav::hybrid {

/**
 * One setting of the block: a number (fixed), or `[min, max]` drawn uniformly per episode
 * (domain randomization; whole numbers for the integer settings).
 */
struct DisturbanceRange {
  /** Lower end (the value when fixed). */
  double min = 0.0;
  /** Upper end (== min when fixed). */
  double max = 0.0;

  /** A fixed value. */
  static DisturbanceRange Fixed(double value) { return {value, value}; }
  /** Whether the setting is nonzero somewhere in its range. */
  bool Any() const { return min != 0.0 || max != 0.0; }
};

/**
 * The `disturbances:` block of an env config. Every setting is off by default, and an env
 * without the block (or with every setting off) is bit-identical to one from before the block
 * existed. SI units; σ are standard deviations of independent Gaussian draws per axis.
 *
 * | key                        | unit      | what                                                        |
 * |----------------------------|-----------|-------------------------------------------------------------|
 * | position_noise             | m         | σ on the UAV's own position estimate, per axis              |
 * | velocity_noise             | m/s       | σ on its own (ground) velocity estimate, per axis           |
 * | obstacle_position_noise    | m         | σ on a moving obstacle's position estimate, per axis        |
 * | obstacle_velocity_noise    | m/s       | σ on a moving obstacle's velocity estimate, per axis        |
 * | ray_noise                  | m         | σ on each range ray (clipped to [0, ray_range])             |
 * | track_loss                 | 1         | per decision, probability that a seen moving obstacle is lost |
 * | track_loss_decisions       | decisions | a lost track stays lost 1..this many decisions (uniform)    |
 * | latency                    | steps     | the estimate is the state this many physics steps ago       |
 * | response_time              | s         | τ of the velocity loop's first-order response (0: today's)  |
 * | command_gain_error         | 1         | per episode and axis the command is scaled by U[1−e, 1+e]   |
 * | wind                       | m/s       | mean wind speed, horizontal, its direction uniform per episode |
 * | wind_gust                  | m/s       | σ of the gusts (Ornstein–Uhlenbeck per axis, stationary σ)  |
 * | wind_gust_time             | s         | the gusts' correlation time                                 |
 * | obstacle_speed_scale       | 1         | moving obstacles run their trajectories this much faster    |
 *
 * Fresh noise is drawn every physics step (the supervisor's rate); the observation is the
 * estimate at its decision's last physics step. Own-state noise also shifts the obstacle
 * vectors (they are read from the estimated position). Static obstacles are a known map: exact,
 * never lost. Wind adds to the velocity the vehicle flies (the velocity loop does not reject
 * it): the position moves with v + w, and the velocity sensor reads that ground velocity.
 */
struct DisturbanceConfig {
  /** σ own position, metres. */
  DisturbanceRange position_noise;
  /** σ own velocity, m/s. */
  DisturbanceRange velocity_noise;
  /** σ moving obstacles' positions, metres. */
  DisturbanceRange obstacle_position_noise;
  /** σ moving obstacles' velocities, m/s. */
  DisturbanceRange obstacle_velocity_noise;
  /** σ range rays, metres. */
  DisturbanceRange ray_noise;
  /** Probability per decision that a seen moving obstacle's track is lost, in [0, 1]. */
  DisturbanceRange track_loss;
  /** A lost track returns after 1..track_loss_decisions decisions (uniform). */
  int track_loss_decisions = 5;
  /** Latency of the estimate in whole physics steps (drawn as an integer when a range). */
  DisturbanceRange latency;
  /** τ of the first-order velocity response, seconds (0: the acceleration-limited step). */
  DisturbanceRange response_time;
  /** Command gain error e: each axis's command scaled by a factor drawn in [1 − e, 1 + e]. */
  DisturbanceRange command_gain_error;
  /** Mean wind speed, m/s (horizontal; the direction is drawn per episode). */
  DisturbanceRange wind;
  /** Stationary σ of the wind gusts per axis, m/s. */
  DisturbanceRange wind_gust;
  /** Correlation time of the gusts, seconds (> 0). */
  double wind_gust_time_s = 2.0;
  /** Moving obstacles' speed factor (1: as the scenario says; > 0). */
  DisturbanceRange obstacle_speed_scale = DisturbanceRange::Fixed(1.0);

  /** Whether any setting is on (else the env runs exactly as without the block). */
  bool Enabled() const;
  /** Whether the policy's (and supervisor's) view differs from the truth (noise, loss, latency). */
  bool EstimatesState() const;
  /**
   * Checks every setting (finite, min ≤ max, σ ≥ 0, probabilities in [0, 1], whole latencies
   * in [0, 100], speed scale > 0, ...).
   * @throws geometry::ConfigError "<source>: disturbances.<key>: <what>, got <value>".
   */
  void Validate(const std::string& source) const;
};

/**
 * Reads a `disturbances:` map (`node`; null or empty: everything off) of `source` into a config;
 * keys as in DisturbanceConfig, errors named "<section>.<key>". Validated.
 * @throws geometry::ConfigError for an unknown key, a wrong type or a bad value.
 */
DisturbanceConfig DisturbancesFromYaml(const YAML::Node& node, const std::string& source,
                                       const std::string& section = "disturbances");
/** DisturbancesFromYaml for YAML (or JSON) text of the block; `source` names it in errors. */
DisturbanceConfig DisturbancesFromYamlText(const std::string& text, const std::string& source);
/**
 * Loads a disturbances file (e.g. configs/disturbances/realistic.yaml): a map with the block's
 * keys at the top level, or one key `disturbances:` holding them.
 * @throws geometry::ConfigError naming the file for an unreadable file or a bad block.
 */
DisturbanceConfig LoadDisturbances(const std::string& path);
/**
 * The block's settings that differ from "off" as key → text ("0.1" or "[0, 0.2]"), for
 * fingerprints and metadata; empty when nothing is on.
 */
std::map<std::string, std::string> FieldValues(const DisturbanceConfig& config);

/** One episode's disturbances: every range drawn to a value. */
struct DisturbanceLevel {
  double position_noise_m = 0.0;  ///< σ own position, m
  double velocity_noise_mps = 0.0;  ///< σ own velocity, m/s
  double obstacle_position_noise_m = 0.0;  ///< σ moving obstacles' positions, m
  double obstacle_velocity_noise_mps = 0.0;  ///< σ moving obstacles' velocities, m/s
  double ray_noise_m = 0.0;  ///< σ each ray, m
  double track_loss = 0.0;  ///< probability per decision that a track is lost
  int latency_steps = 0;  ///< latency, physics steps
  double response_time_s = 0.0;  ///< τ of the velocity response, s
  /** The command's per-axis gain factors. */
  Eigen::Vector3d command_gain = Eigen::Vector3d::Ones();
  /** The mean wind vector, m/s. */
  Eigen::Vector3d mean_wind = Eigen::Vector3d::Zero();
  double wind_gust_mps = 0.0;  ///< stationary σ of the gusts, m/s
  double obstacle_speed_scale = 1.0;  ///< moving obstacles' speed factor
};

/**
 * The random processes of one episode (seeded from the episode seed, one stream each, so that
 * turning one perturbation on leaves the others' draws unchanged): the drawn level, the wind
 * (mean + Ornstein–Uhlenbeck gusts), track loss and the sensor noise.
 */
class DisturbanceProcess {
 public:
  /** Off: no draws, Level() all defaults. */
  DisturbanceProcess() = default;
  /** Draws the episode's level from `config` and seeds the processes from `episode_seed`. */
  DisturbanceProcess(const DisturbanceConfig& config, uint64_t episode_seed);

  /** The drawn level. */
  const DisturbanceLevel& level() const { return level_; }
  /** The wind now, m/s. */
  const Eigen::Vector3d& wind() const { return wind_; }
  /** Advances the gusts by dt (exact OU discretisation). */
  void AdvanceWind(double dt);

  /** A sensor-noise vector with σ per axis. */
  Eigen::Vector3d Noise(double sigma);
  /** A scalar sensor-noise draw with σ. */
  double Noise1(double sigma);

  /**
   * A new decision: each moving obstacle of `moving` (indices) that is tracked is lost with
   * probability track_loss for 1..track_loss_decisions decisions; lost ones count down.
   */
  void AdvanceTracks(const std::vector<int>& moving, int num_obstacles);
  /** Whether obstacle i's track is lost at this decision. */
  bool Lost(int i) const { return i < static_cast<int>(lost_for_.size()) && lost_for_[i] > 0; }

 private:
  DisturbanceLevel level_;
  int track_loss_decisions_ = 1;
  double gust_time_s_ = 2.0;
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d wind_ = Eigen::Vector3d::Zero();
  std::vector<int> lost_for_;  // per obstacle: decisions left lost
  core::Rng wind_rng_;
  core::Rng track_rng_;
  core::Rng noise_rng_;
};

}  // namespace uavnav::hybrid
