#pragma once
/**
 * @file
 * The paper's navigation MDP (paper §3.3–3.5, DESIGN §3) as a policy::Environment.
 */

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/episode_info.h"
#include "uavnav/hybrid/kinematics.h"
#include "uavnav/hybrid/observation_builder.h"
#include "uavnav/hybrid/perceived_state.h"
#include "uavnav/policy/environment.h"

namespace uavnav::hybrid {

/** The four reward terms of the last step (paper Eq. (8)–(12)); reward = their sum. */
struct RewardTerms {
  /** R1 = d_prev − d, progress toward the goal, Eq. (8). */
  double progress = 0.0;
  /** R2 = 10·max(0, 3 − d) + 20·max(0, 2 − d) (+ success_bonus on success), Eq. (9). */
  double goal = 0.0;
  /** R3, the obstacle term, Eq. (10) with the profile's rule below the safety distance. */
  double obstacle = 0.0;
  /** R4, the hover penalty, Eq. (11). */
  double hover = 0.0;

  /** R_total = R1 + R2 + R3 + R4, Eq. (12). */
  double Total() const { return progress + goal + obstacle + hover; }
};

/**
 * UAV navigation among static and moving obstacles (DESIGN §3).
 *
 * One env step is one decision: the action a ∈ [-1, 1]³ (entries outside are clipped) → velocity
 * command (ActionToVelocity), held for n = action_repeat physics substeps of dt. Each substep
 * runs the acceleration-limited response and clamps (PredictKinematics), moves the obstacles to
 * the new time and makes one clearance pass (World::NearestK with k = 3, exact clearances only
 * for the obstacles that can be among the 3 nearest), which feeds the collision and safety tests, the reward and (after the last substep) the observation. With
 * n = 1 a decision is one physics step.
 *
 * Observation (every component clipped to [-1, 1]; L = bounds_max − bounds_min):
 *  - [0, 3)   (p − bounds_min) / L          (= p / (60, 60, 30) for the default bounds)
 *  - [3, 6)   v / 1.5 m/s
 *  - [6, 15)  for the 3 obstacles of smallest clearance, ascending: (q_k − p) / sensing_range,
 *             q_k the obstacle's nearest surface point; a missing obstacle (fewer than 3
 *             active) reads (1, 1, 1), "beyond sensing range"
 *  - extended27 only: [15, 18) (goal − p) / max_i L_i (= /60 m by default);
 *             [18, 27) the same 3 obstacles' centre velocities minus v, / 1.5 m/s (0 if missing)
 *  - rays (61 dims), for layouts never seen in training: [0, 27) as extended27, except that
 *             the 3 obstacles are the nearest MOVING ones (dynamic entries of the scenario; the
 *             static ones are seen by the rays instead); then
 *             [27, 61) range_j / ray_range for the kRayCount world-frame directions of
 *             RayDirections(): the distance from the UAV centre along direction j to the first
 *             static-obstacle surface or wall of the flight volume (bounds, floor at
 *             min_altitude), clipped to ray_range (1 = free within reach, 0 = inside or on a
 *             surface). Static obstacles are prepared once per Reset (geometry::RayScene) from
 *             the env's current world, so generated layouts are seen as they are.
 *  - egocentric (59 dims), for any mission and area: no entry reads an absolute position or
 *             the bounds' size. In the goal-aligned frame F (turned about z by frame_yaw(), so
 *             that the goal lies along +x): [0, 3) v_F / 1.5 m/s; [3, 6) the unit goal
 *             direction in F; [6] d / (d + 10 m), d the goal distance; [7, 16) the 3 nearest
 *             moving obstacles' (q_k − p)_F / sensing_range ((1, 1, 1) if missing); [16, 25)
 *             their relative velocities in F / 1.5 m/s (0 if missing); [25, 59) the rays of
 *             `rays`, turned into F. The action is read in F too (ActionToVelocityCommand).
 *             egocentric_world: the same entries in the world frame (frame_yaw() = 0).
 *
 * Reward per decision, d = |goal − p| after substep k (d_0 before the decision, d_m after the
 * last flown substep m ≤ n), c_k = min clearance after substep k:
 *  - R1 = d_0 − d_m (the sum of the substeps' progress)                          Eq. (8)
 *  - R2 = Φ(d) = 10·max(0, 3 − d) + 20·max(0, 2 − d) as a rate: (1/n)·Σ_k Φ(d_k) (per_step),
 *    or Φ(d_m) − Φ(d_0) (difference); d_k < success_radius: + success_bonus, success
 *    (the paper lists the bands as cases; summing keeps R2 continuous at d = 2)   Eq. (9)
 *  - R3 = −2/c for safety_distance ≤ c < caution_distance, as a rate (1/n)·Σ_k;  Eq. (10)
 *    below safety_distance: paper: safety_penalty once and collision;
 *    hybrid: safety_penalty as a rate and a safety violation, or contact_penalty once and
 *    collision when c_k ≤ 0
 *  - R4 = hover_penalty when the UAV is hovering: at least hover_window decisions were taken
 *    and max_{k=1..W} |p_t − p_{t−k}| < hover_displacement (W = hover_window, positions at
 *    decisions; p_0 is the reset position). From rest, the 20th still step is the first
 *    one penalised.                                                              Eq. (11)
 * Rate terms are divided by n so that a decision of n substeps pays what one step of n·dt
 * pays when nothing changes within it (the measured lead trained with a coarse 0.5 s step);
 * event terms (R1, the difference form of R2, the bonus and the collision penalties) are paid
 * once. The episode ends at the first substep with a collision or success. A collision on the
 * same substep as d < success_radius counts as a collision (no bonus). A terminal decision at
 * max_steps is terminated, not truncated; otherwise decision max_steps is truncated (timeout).
 *
 * What the UAV knows is a PerceivedState (perception()): the truth, or with sensing
 * disturbances the estimate. The observation is written from it by an ObservationBuilder — the
 * one a FlightStack uses too — so the simulator, the flight stack and the ROS node read alike.
 *
 * Not thread-safe (one env per thread); const accessors can be read between steps.
 */
class UavNavEnv : public policy::Environment {
 public:
  /** The observation's velocity normaliser, m/s (the policy's per-axis horizontal limit). */
  static constexpr double kObservationSpeedScale = ObservationBuilder::kSpeedScale;
  /** Obstacles in the observation. */
  static constexpr int kNearestObstacles = kObservedObstacles;
  /** Rays of the `rays` observation: 16 horizontal + 2 × 8 at ±35° elevation + up + down. */
  static constexpr int kRayCount = hybrid::kRayCount;
  /** Elevation of the two inclined rings of rays, degrees. */
  static constexpr double kRayElevationDeg = ObservationBuilder::kRayElevationDeg;

  /**
   * The `rays` observation's unit directions, world frame, in observation order: 16 horizontal
   * at azimuth 22.5°·k from +x toward +y (k = 0..15); 8 at +35° elevation at azimuth 45°·k;
   * 8 at −35° at azimuth 45°·k; +z; −z. World frame, not the UAV's: the UAV is a point mass
   * without a heading, and the position, velocity and goal vector are in the world frame too.
   */
  static const std::vector<Eigen::Vector3d>& RayDirections() {
    return ObservationBuilder::RayDirections();
  }

  /**
   * @param scenario the obstacles, bounds, start and goal (shared, never modified); with a
   *   `layout:` section, a generator: every Reset flies the layout of its seed.
   * @param config validated here.
   * @throws geometry::ConfigError when config is invalid or scenario is null.
   * The env must be Reset before the first Step.
   */
  UavNavEnv(std::shared_ptr<const geometry::Scenario> scenario, EnvConfig config);

  /** One obstacle as the UAV perceives it (the truth, or with disturbances its estimate). */
  using PerceivedObstacle = hybrid::PerceivedObstacle;
  /**
   * What the UAV knows at the current physics step (PerceivedState): the observation is written
   * from it, every controller and (with SupervisorConfig's estimate view) the supervisor decide
   * on it. Without disturbances (or with only vehicle and wind ones) it is the truth: the
   * state, every active moving obstacle tracked exactly, the nearest obstacles of the clearance
   * pass. With sensing disturbances (DisturbanceConfig::EstimatesState) it is the state
   * `latency` physics steps ago plus noise, every seen moving obstacle from there (lost tracks
   * left out; the static map exact), and each ray's noise.
   */
  using Perception = PerceivedState;

  /** A physics substep's velocity command and the limits it is flown with. */
  struct SubstepCommand {
    /** Velocity command, m/s. */
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
    /** Its limits (the policy's, or KinematicLimits::Emergency for maneuvers). */
    KinematicLimits limits;
  };
  /**
   * Called before every physics substep of a decision with the decision's command, which it
   * may replace for that substep (the safety supervisor does, DESIGN §6). It must leave a
   * finite command and valid limits.
   */
  using SubstepHook = std::function<void(const UavNavEnv& env, SubstepCommand* command)>;

  /** 15 (paper15), 27 (extended27), 61 (rays) or 59 (egocentric, egocentric_world). */
  int observation_dim() const override { return builder_.dim(); }
  /** 3: (a_x, a_y, a_z). */
  int action_dim() const override { return 3; }

  /**
   * Starts the episode `seed`: the active dynamic subset and phases from
   * geometry::SampleEpisode(scenario, seed), UAV at the scenario start at rest, t = 0.
   * For a generator scenario, the World is rebuilt on the seed's layout
   * (geometry::SampleLayout with planning::MakeLayoutPathCheck) when its layout index
   * differs from the current one; a fixed scenario keeps its World (no allocation).
   * @throws geometry::ConfigError when a layout cannot satisfy its constraints.
   */
  policy::Observation Reset(uint64_t seed) override;

  /**
   * One decision: the action (clipped to [-1, 1]) mapped to a velocity command with the
   * policy's limits (KinematicLimits::Policy), held for action_repeat physics substeps.
   * @throws std::invalid_argument for a wrong size or a non-finite entry; the state is untouched.
   * @throws std::logic_error before Reset or after the episode ended.
   */
  policy::StepResult Step(const Eigen::Ref<const policy::Action>& action) override;

  /**
   * Step(action) with `hook` consulted before each physics substep.
   * @throws as Step; std::invalid_argument when the hook leaves a non-finite command.
   */
  policy::StepResult Step(const Eigen::Ref<const policy::Action>& action, const SubstepHook& hook);

  /**
   * One decision with a raw velocity command and the given limits (e.g.
   * KinematicLimits::Emergency for maneuvers), held for action_repeat substeps; rewards,
   * termination and statistics exactly as Step.
   * @throws std::invalid_argument for a non-finite command or invalid limits (min > max,
   * max_accel ≤ 0 or non-finite); the state is untouched.
   * @throws std::logic_error before Reset or after the episode ended.
   */
  policy::StepResult StepVelocityCommand(const Eigen::Vector3d& velocity_command,
                                         const KinematicLimits& limits);
  /** StepVelocityCommand with `hook` consulted before each physics substep. */
  policy::StepResult StepVelocityCommand(const Eigen::Vector3d& velocity_command,
                                         const KinematicLimits& limits, const SubstepHook& hook);

  /**
   * Counts the decision just taken as (partly) flown by the safety supervisor;
   * `interventions_started` takeovers began in it (counted in supervisor_interventions).
   */
  void RecordSupervisedStep(int interventions_started);

  /** The current observation (what Reset/Step last returned). */
  policy::Observation CurrentObservation() const;

  /**
   * ActionToVelocity with this env's config, turned from the observation's frame into the
   * world frame (the goal-aligned frame of `egocentric`; the identity for the others).
   */
  Eigen::Vector3d ActionToVelocityCommand(const Eigen::Vector3f& action) const {
    return builder_.frame().ActionToVelocityCommand(config_, action);
  }
  /** The inverse: a world-frame velocity command as this env's action. */
  Eigen::Vector3f VelocityCommandToAction(const Eigen::Vector3d& velocity) const {
    return builder_.frame().VelocityCommandToAction(config_, velocity);
  }
  /**
   * Heading of the observation's horizontal frame, radians from +x toward +y: the direction
   * to the goal (`egocentric`; held while the goal is within 0.5 m horizontally), else 0.
   */
  double frame_yaw() const { return builder_.frame().yaw(); }
  /** The observation's frame. */
  const ActionFrame& frame() const { return builder_.frame(); }
  /** A frame vector in world coordinates (turned about z by frame_yaw()). */
  Eigen::Vector3d FrameToWorld(const Eigen::Vector3d& v) const { return builder_.frame().ToWorld(v); }
  /** A world vector in the observation's frame. */
  Eigen::Vector3d WorldToFrame(const Eigen::Vector3d& v) const {
    return builder_.frame().FromWorld(v);
  }

  /** Simulated time, seconds (physics substeps · dt). */
  double time() const { return world_.time(); }
  /** UAV centre, metres. */
  const Eigen::Vector3d& position() const { return state_.position; }
  /** UAV velocity, m/s. */
  const Eigen::Vector3d& velocity() const { return state_.velocity; }
  /** Position and velocity. */
  const UavState& state() const { return state_; }
  /** Goal position of the current layout, metres. */
  const Eigen::Vector3d& goal() const { return world_.scenario().goal(); }
  /** Distance from the UAV centre to the goal, metres. */
  double goal_distance() const { return goal_distance_; }
  /** The obstacles at the current time (positions, velocities, clearance queries). */
  const geometry::World& world() const { return world_; }
  /**
   * The scenario being flown: the current episode's layout for a generator scenario (valid
   * from the first Reset; its obstacles, start and goal), else the file's scenario. Controllers,
   * the supervisor and observations read obstacles from here or from world(), never from the
   * file.
   */
  const geometry::Scenario& scenario() const { return world_.scenario(); }
  /** The same, shared (e.g. for a planner built per layout). */
  const std::shared_ptr<const geometry::Scenario>& scenario_ptr() const {
    return world_.scenario_ptr();
  }
  /** The scenario the env was built with (a generator when it has a layout section). */
  const geometry::Scenario& source_scenario() const { return *scenario_; }
  /** Layout index of the current episode (0 for a fixed scenario). */
  uint64_t layout_index() const { return layout_index_; }
  /** The settings. */
  const EnvConfig& config() const { return config_; }
  /** Where the UAV centre may be (bounds, floor at min_altitude). */
  const FlightVolume& flight_volume() const { return context_.volume; }
  /** The policy's command limits. */
  const KinematicLimits& policy_limits() const { return context_.policy_limits; }
  /** Emergency maneuvers' command limits. */
  const KinematicLimits& emergency_limits() const { return context_.emergency_limits; }
  /** The flight's fixed facts (settings, flight volume, limits) for a FlightStack. */
  const FlightContext& flight_context() const { return context_; }
  /** Minimum clearance at the current state (+inf with no active obstacle), metres. */
  double min_clearance() const { return min_clearance_; }
  /** Number of valid entries of nearest_clearances() (≤ kNearestObstacles). */
  int num_nearest() const { return num_nearest_; }
  /** The nearest obstacles at the current state, ascending clearance; first num_nearest(). */
  const std::array<geometry::ObstacleClearance, kNearestObstacles>& nearest_clearances() const {
    return nearest_;
  }
  /** Reward terms of the last step (zero after Reset). */
  const RewardTerms& last_reward_terms() const { return last_terms_; }
  /** Statistics of the current (or just finished) episode. */
  const EpisodeInfo& episode_info() const { return info_; }
  /** Decisions (env steps) taken in this episode. */
  int steps() const { return info_.steps; }
  /** Decisions this episode may take before its timeout (EpisodeMaxSteps of its mission). */
  int max_steps() const { return max_steps_; }
  /** Physics substeps taken in this episode (steps() · action_repeat unless it ended early). */
  int64_t physics_steps() const { return physics_steps_; }
  /** True after Reset and before the episode ended. */
  bool running() const { return reset_done_ && info_.outcome == Outcome::kRunning; }
  /**
   * What the UAV knows now (the truth unless sensing disturbances are on). The truth's tracks
   * reach at least track_range_m (PerceivedState::tracks_range_m; the estimate's: every track).
   */
  const PerceivedState& perception(
      double track_range_m = std::numeric_limits<double>::infinity()) const {
    return estimating_ ? perception_ : true_perception(track_range_m);
  }
  /**
   * The truth as a PerceivedState (own state exact, the clearance pass's nearest lists, the
   * active moving obstacles tracked exactly), whatever the disturbances: what the UAV knows
   * without them, and the oracle view of SupervisorView::kTruth under them. Its tracks are
   * every moving obstacle that can come within track_range_m of the UAV (geometry::TrackWithin;
   * +inf: geometry::TrackAll), so that a reader of the nearest ones does not pay for every
   * trajectory of a large map. Filled when first asked for after each physics step (the tracks
   * again when a longer range is asked for).
   */
  const PerceivedState& true_perception(
      double track_range_m = std::numeric_limits<double>::infinity()) const;
  /** This episode's disturbances (their drawn level, the wind now). */
  const DisturbanceProcess& disturbance() const { return disturbance_; }
  /** The velocity over ground, m/s: velocity() plus the wind. */
  Eigen::Vector3d ground_velocity() const {
    return wind_on_ ? Eigen::Vector3d(state_.velocity + disturbance_.wind()) : state_.velocity;
  }

  /**
   * For tests and benchmarks: with `on`, every physics step computes the exact clearance to
   * every active obstacle (geometry::World::set_exhaustive), as before culling. Observations,
   * rewards and episode info are bit-identical either way; off by default.
   */
  void set_exhaustive_clearances(bool on) { exhaustive_clearances_ = on; }

  /**
   * With `on` false, Step and StepVelocityCommand return an empty observation: for a loop that
   * flies a FlightStack, whose ObservationBuilder writes its own from perception() (the same
   * values), so that a decision writes one observation, not two. CurrentObservation() still
   * writes it. On by default.
   */
  void set_observations_written(bool on) { observations_written_ = on; }

 private:
  void CheckCanStep() const;
  // One decision of action_repeat substeps of `command`, each offered to `hook` if set.
  policy::StepResult Advance(const SubstepCommand& command, const SubstepHook* hook);
  void UpdateClearances();
  bool Hovering(const Eigen::Vector3d& p) const;
  void RememberPosition(const Eigen::Vector3d& p);
  // Copies the position and goal distance into info_ (after Reset and every step).
  void RecordFinalState();
  /** The flight context of a scenario's (or a layout's) bounds. */
  void SetFlightVolume(const geometry::Scenario& scenario);
  void WriteObservation(policy::Observation* out) const { builder_.Write(observed_state(), out); }
  // perception() with the truth's tracks left stale: what the observation and frame read.
  const PerceivedState& observed_state() const;
  // Starts the episode's disturbances (Reset).
  void ResetDisturbances(uint64_t seed);
  // truth_ from the true state (true_perception()).
  void PerceiveTruth() const;
  // perception_ as the estimate of the state `latency` physics steps ago, with noise.
  void PerceiveEstimate();
  // The vehicle response of the next physics substep (gain, lag, wind).
  VehicleResponse Response() const;
  // Whether the observation lists the nearest moving obstacles (and sees statics by rays).
  bool ReadsMovingObstacles() const { return ReadsRays(config_.observation); }

  std::shared_ptr<const geometry::Scenario> scenario_;  // the file's (maybe a generator)
  EnvConfig config_;
  geometry::LayoutPathCheck path_check_;
  geometry::World world_;  // on the current layout
  uint64_t layout_index_ = 0;
  bool layout_built_ = false;  // world_ holds layout layout_index_
  FlightContext context_;  // volume and limits of the current layout
  ObservationBuilder builder_;

  UavState state_;
  double goal_distance_ = 0.0;
  double min_clearance_ = 0.0;
  int num_nearest_ = 0;
  std::array<geometry::ObstacleClearance, kNearestObstacles> nearest_{};
  // `rays` only: the nearest moving obstacles at the current state, ascending clearance.
  int num_moving_ = 0;
  std::array<geometry::ObstacleClearance, kNearestObstacles> moving_{};
  bool exhaustive_clearances_ = false;  // set_exhaustive_clearances
  bool observations_written_ = true;    // set_observations_written
  // Disturbances (DESIGN §12): the episode's processes; what is on; the true states of the
  // last latency + 1 physics steps (ring, position and velocity over ground); the moving
  // obstacles of the episode.
  DisturbanceProcess disturbance_;
  bool disturbed_ = false;   // any disturbance on
  int max_steps_ = 0;         // this episode's (EpisodeMaxSteps)
  bool estimating_ = false;  // sensing disturbances on: perception_ is an estimate
  bool wind_on_ = false;
  std::vector<UavState> history_;
  std::vector<int> moving_active_;
  PerceivedState perception_;  // the estimate (sensing disturbances on)
  std::vector<PerceivedObstacle> seen_;  // the estimate's obstacles, ascending distance (scratch)
  mutable PerceivedState truth_;   // true_perception(), filled on demand
  mutable bool truth_stale_ = true;
  mutable bool tracks_stale_ = true;  // truth_.tracks are not of this physics step
  RewardTerms last_terms_;
  EpisodeInfo info_;
  bool reset_done_ = false;
  int64_t physics_steps_ = 0;

  // Hover window: the last hover_window positions (p_0 included), a ring buffer sized once.
  std::vector<Eigen::Vector3d> recent_positions_;
  int recent_next_ = 0;   // slot of the oldest entry (next to overwrite)
  int recent_count_ = 0;  // valid entries
};

}  // namespace uavnav::hybrid
