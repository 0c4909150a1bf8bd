#pragma once
/**
 * @file
 * Everything uavnav_node decides, without ROS: accepts or refuses its messages, watches their
 * age, builds the PerceivedState and flies the FlightStack on it (DESIGN §13). The node only
 * converts messages (messages.h) and publishes what Decide() and Watch() return.
 */

#include <Eigen/Core>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "uavnav/core/enum_names.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/flight_stack.h"
#include "uavnav/hybrid/perceived_state.h"
#include "uavnav/hybrid/supervisor_config.h"
#include "uavnav/ros/input_watchdog.h"
#include "uavnav/ros/messages.h"
#include "uavnav/ros/track_table.h"

namespace uavnav::ros {

/** What the node is doing (the `status` topic's mode). */
enum class NavigationMode {
  kWaiting,      ///< no goal, no odometry or no obstacle snapshot yet: holding
  kPolicy,       ///< flying the controller's command
  kEmergency,    ///< the safety supervisor flies an emergency maneuver
  kHolding,      ///< an input is stale (or the command was not finite): stop and hold
  kGoalReached,  ///< within the env's success radius of the goal: holding there
};
/** "waiting", "policy", "emergency_maneuver", "holding", "goal_reached". */
const core::EnumNames<NavigationMode>& NavigationModeNames();
/** The mode's name (NavigationModeNames). */
std::string ToString(NavigationMode mode);

/** The node's settings besides the env, the controller and the supervisor. */
struct NavigationConfig {
  /** The frames it accepts. */
  FrameNames frames;
  /** How old odometry and obstacle snapshots may be. */
  WatchdogConfig watchdog;
  /**
   * Decide only on an odometry message together with the obstacle snapshot of the same stamp
   * (a simulator stepping in lockstep); false: on every odometry message, the latest snapshot's
   * tracks moved on to its stamp at their velocities.
   */
  bool synchronous = false;
  /** Shape slots for tracked obstacles before the map is compacted (TrackTable). */
  int max_obstacle_slots = 1000;
  /**
   * > 0: every goal is flown at this altitude, metres (rviz's 2D goal tool sends z = 0);
   * 0: goals keep their z.
   */
  double goal_altitude_m = 0.0;
  /** Seeds the controller at the start of every mission. */
  uint64_t seed = 0;
  /**
   * What the sensors cannot tell, told to the supervisor (its estimate view); all zero (the
   * default): the inputs are taken as exact, as in the perfect simulator.
   */
  hybrid::SensingUncertainty uncertainty;

  /** @throws core::ConfigError "<source>: <field>: ..." for the first bad field. */
  void Validate(const std::string& source = "NavigationConfig") const;
};

/** One command of the node: what goes out on cmd_vel and status. */
struct NavigationCommand {
  /** The stamp of the odometry it decided on (a watchdog hold: the time of the check), s. */
  double stamp_s = 0.0;
  /**
   * Velocity command, map frame (ENU), m/s; zero while holding or waiting. Never outward on an
   * axis where the UAV is at or past the flight volume's bound (the floor: min_altitude).
   */
  Eigen::Vector3d velocity_mps = Eigen::Vector3d::Zero();
  /** Whether it is flown at the emergency limits (the supervisor flies a maneuver). */
  bool emergency_limits = false;
  /** What the node is doing. */
  NavigationMode mode = NavigationMode::kWaiting;
  /** Why it holds or waits ("" when flying). */
  std::string reason;
  /** The believed smallest clearance (static map and tracks), metres; NaN when unknown. */
  double clearance_m = std::numeric_limits<double>::quiet_NaN();
  /** Distance to the goal, metres; NaN when unknown. */
  double goal_distance_m = std::numeric_limits<double>::quiet_NaN();
  /** The supervisor's decision (trigger kNone: the controller's command). */
  hybrid::SupervisorDecision decision;
  /** Whether the controller decided anew (every decision interval). */
  bool proposed = false;
  /** Tracked obstacles in the state decided on. */
  int tracks = 0;
};

/**
 * The navigation node's logic. Messages go in through Accept*() (each returns "" or the reason
 * it was refused; a refused message changes nothing); ReadyToDecide() says when a new odometry
 * message (with its snapshot, when synchronous) awaits a decision; Decide() makes it; Watch()
 * holds the UAV between decisions while an input is stale.
 *
 * A decision on the perceived state s (time = odometry stamp − the mission's first one):
 *  - waiting (no goal or input yet) or holding (InputWatchdog stale) → zero velocity;
 *  - goal distance < the env's success radius → goal reached, zero velocity, until a new goal;
 *  - else the FlightStack: Reset at a mission's first decision, Propose at the first decision,
 *    after a hold and whenever a decision interval (action_repeat · dt) has passed since the
 *    last proposal (within half a dt), then Supervise: the controller's command at the policy's
 *    limits or the supervisor's maneuver at the emergency limits, as UavNavEnv flies them
 *    (simulated_flight.h). A non-finite command (no supervisor) holds.
 * Not thread-safe.
 */
class NavigationCore {
 public:
  /**
   * @param map the static map and the known moving obstacles' shapes (a fixed scenario); its
   *   bounds and min_altitude are the flight volume.
   * @param env the env settings (observation, dt, limits; a checkpoint's already applied).
   * @param controller the decision maker (not null).
   * @param supervisor the supervisor's settings, or nullopt for none.
   * @throws core::ConfigError for an invalid config or env, a null map or controller.
   */
  NavigationCore(std::shared_ptr<const geometry::Scenario> map, const hybrid::EnvConfig& env,
                 std::unique_ptr<hybrid::Controller> controller,
                 std::optional<hybrid::SupervisorConfig> supervisor, NavigationConfig config);

  /**
   * Takes an odometry message, or refuses it: OdometryProblem, or a stamp not newer than the
   * last accepted one.
   */
  std::string AcceptOdometry(const OdometryInput& odometry);
  /** Takes an obstacle snapshot, or refuses it: SnapshotProblem, or older than the last one. */
  std::string AcceptObstacles(const ObstacleSnapshot& snapshot);
  /** Takes a goal (a new mission; at goal_altitude_m when set), or refuses it: GoalProblem. */
  std::string AcceptGoal(const GoalInput& goal);

  /** Whether an accepted odometry message (and, synchronous, its snapshot) awaits Decide(). */
  bool ReadyToDecide() const;
  /** The command for the latest odometry at ROS time now_s. */
  NavigationCommand Decide(double now_s);
  /**
   * Between decisions: a hold (or waiting) command stamped now_s while the watchdog finds an
   * input stale or missing, else nothing. Never when synchronous (each command answers one
   * state of a lockstep simulator; Decide still holds on stale inputs).
   */
  std::optional<NavigationCommand> Watch(double now_s);

  /** The last perceived state decided on. */
  const hybrid::PerceivedState& state() const { return state_; }
  /** The flight's fixed facts. */
  const hybrid::FlightContext& context() const { return context_; }
  /** The map and the tracks. */
  const TrackTable& tracks() const { return table_; }
  /** The flight stack. */
  const hybrid::FlightStack& stack() const { return stack_; }
  /** Whether an odometry message has been accepted. */
  bool has_odometry() const { return has_odometry_; }
  /** The latest accepted odometry (valid when has_odometry()). */
  const OdometryInput& odometry() const { return odometry_; }
  /** Whether a goal has been accepted. */
  bool has_goal() const { return has_goal_; }
  /** The goal, metres (valid when has_goal()). */
  const Eigen::Vector3d& goal() const { return goal_; }
  /** Missions started (accepted goals). */
  int missions() const { return missions_; }
  /** The settings. */
  const NavigationConfig& config() const { return config_; }

 private:
  NavigationCommand Hold(NavigationMode mode, const std::string& reason, double stamp_s);
  void BuildState();

  NavigationConfig config_;
  hybrid::FlightContext context_;
  TrackTable table_;
  InputWatchdog watchdog_;
  hybrid::FlightStack stack_;
  hybrid::PerceivedState state_;
  OdometryInput odometry_;
  Eigen::Vector3d odometry_velocity_ = Eigen::Vector3d::Zero();
  bool has_odometry_ = false;
  bool new_odometry_ = false;
  Eigen::Vector3d goal_ = Eigen::Vector3d::Zero();
  bool has_goal_ = false;
  bool started_ = false;     // the stack was Reset for this mission
  bool reached_ = false;     // this mission's goal was reached
  bool propose_due_ = true;  // the next decision proposes anew
  double mission_start_s_ = 0.0;
  double last_proposal_s_ = 0.0;
  int missions_ = 0;
};

}  // namespace uavnav::ros
