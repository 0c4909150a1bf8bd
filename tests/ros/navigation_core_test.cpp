// The navigation node's decisions without ROS: waiting, flying, holding on stale inputs and
// resuming, goal reached, refusals; and the whole loop — SimulationCore's messages into
// NavigationCore, its commands back — against the same missions flown in-process
// (FlyDecision): bit-identical flights.
#include "uavnav/ros/navigation_core.h"

#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "uavnav/hybrid/controller_factory.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/ros/flight_map.h"
#include "uavnav/ros/simulation_core.h"

namespace uavnav::ros {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::shared_ptr<const geometry::Scenario> Corridor() {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::FromYaml("name: corridor\nbounds: {min: [0, 0, 0], max: [60, 20, "
                                   "20]}\nstart: [5, 10, 5]\ngoal: [55, 10, 5]\n"
                                   "static_obstacles:\n  - {name: post, shape: cylinder, radius: "
                                   "1, height: 20, position: [30, 2, 10]}\n",
                                   "corridor"));
}

class NanController : public hybrid::Controller {
 public:
  std::string name() const override { return "nan"; }
  policy::Action Act(const hybrid::ControlInput&) override {
    return policy::Action::Constant(3, NAN);
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<NanController>(); }
};

// Commands one velocity, whatever it sees.
class FixedController : public hybrid::Controller {
 public:
  explicit FixedController(const Eigen::Vector3d& velocity) : velocity_(velocity) {}
  std::string name() const override { return "fixed"; }
  policy::Action Act(const hybrid::ControlInput& input) override {
    return input.ToAction(velocity_);
  }
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<FixedController>(velocity_);
  }

 private:
  Eigen::Vector3d velocity_;
};

OdometryInput Odometry(double stamp, const Eigen::Vector3d& p) {
  OdometryInput o;
  o.stamp_s = stamp;
  o.frame_id = "map";
  o.child_frame_id = "base_link";
  o.position = p;
  return o;
}

ObstacleSnapshot Empty(double stamp) {
  ObstacleSnapshot s;
  ObstacleMarker open;
  open.action = kMarkerDeleteAll;
  open.frame_id = "map";
  open.stamp_s = stamp;
  s.markers.push_back(open);
  s.receipt_s = stamp;
  return s;
}

GoalInput Goal(const Eigen::Vector3d& p) {
  GoalInput g;
  g.frame_id = "map";
  g.position = p;
  return g;
}

NavigationCore StraightCore(std::optional<hybrid::SupervisorConfig> supervisor = std::nullopt) {
  hybrid::EnvConfig env;
  env.action_repeat = 5;
  return NavigationCore(Corridor(), env, std::make_unique<hybrid::StraightController>(), supervisor,
                        NavigationConfig{});
}

TEST_CASE("navigation: waits for odometry, obstacles and a goal, then flies the controller") {
  NavigationCore core = StraightCore();
  NavigationCommand c = core.Decide(100.0);
  CHECK(c.mode == NavigationMode::kWaiting);
  CHECK(c.reason == "no odometry yet");
  REQUIRE(core.AcceptOdometry(Odometry(100.0, {5, 10, 5})).empty());
  CHECK(core.ReadyToDecide());
  c = core.Decide(100.0);
  CHECK(c.mode == NavigationMode::kWaiting);
  CHECK(c.reason == "no goal yet");
  CHECK_FALSE(core.ReadyToDecide());
  REQUIRE(core.AcceptGoal(Goal({55, 10, 5})).empty());
  REQUIRE(core.AcceptOdometry(Odometry(100.1, {5, 10, 5})).empty());
  c = core.Decide(100.1);
  CHECK(c.mode == NavigationMode::kWaiting);
  CHECK(c.reason == "no obstacle snapshot yet");
  REQUIRE(core.AcceptObstacles(Empty(100.1)).empty());
  REQUIRE(core.AcceptOdometry(Odometry(100.2, {5, 10, 5})).empty());
  c = core.Decide(100.2);
  CHECK(c.mode == NavigationMode::kPolicy);
  CHECK(c.proposed);
  CHECK(c.stamp_s == 100.2);
  CHECK(c.velocity_mps.isApprox(Eigen::Vector3d(1.5, 0, 0)));
  CHECK_FALSE(c.emergency_limits);
  CHECK(c.goal_distance_m == Approx(50));
  // The post (radius 1 at (30, 2)): |(25, -8)| - 1 - 0.3 m away.
  CHECK(c.clearance_m == Approx(std::hypot(25.0, 8.0) - 1.3).epsilon(1e-12));
  CHECK(core.missions() == 1);
}

TEST_CASE("navigation: no command out of the flight volume where the UAV is at its bound") {
  hybrid::EnvConfig env;
  env.action_repeat = 1;
  env.min_vertical_speed_mps = -1.0;
  const auto core_flying = [&](const Eigen::Vector3d& velocity) {
    NavigationCore core(Corridor(), env, std::make_unique<FixedController>(velocity), std::nullopt,
                        NavigationConfig{});
    core.AcceptGoal(Goal({55, 10, 5}));
    return core;
  };
  double t = 300.0;
  const auto command_at = [&t](NavigationCore* core, double z) {
    t += 0.1;
    core->AcceptObstacles(Empty(t));
    core->AcceptOdometry(Odometry(t, {20, 10, z}));
    const NavigationCommand command = core->Decide(t);
    REQUIRE(command.mode == NavigationMode::kPolicy);
    CHECK(command.velocity_mps.x() == Approx(1.0));
    return command.velocity_mps.z();
  };
  const double floor = std::max(0.0, Corridor()->min_altitude());
  // Above the floor the controller's descent; at or below it (an estimate may be) none, and no
  // climb added either.
  NavigationCore down = core_flying({1.0, 0.0, -1.0});
  CHECK(command_at(&down, 5.0) == Approx(-1.0));
  CHECK(command_at(&down, floor + 0.05) == Approx(-1.0));
  CHECK(command_at(&down, floor) == 0.0);
  CHECK(command_at(&down, floor - 0.2) == 0.0);
  // The ceiling (bounds max z = 20): the climb below it, none at it.
  NavigationCore up = core_flying({1.0, 0.0, 1.0});
  CHECK(command_at(&up, 19.9) == Approx(1.0));
  CHECK(command_at(&up, 20.0) == 0.0);
}

TEST_CASE("navigation: proposes every decision interval, supervises in between") {
  NavigationCore core = StraightCore();
  core.AcceptGoal(Goal({55, 10, 5}));
  int proposals = 0;
  for (int k = 0; k < 11; ++k) {
    const double t = 200.0 + 0.1 * k;
    core.AcceptObstacles(Empty(t));
    core.AcceptOdometry(Odometry(t, {5 + 0.15 * k, 10, 5}));
    const NavigationCommand c = core.Decide(t);
    CHECK(c.proposed == (k % 5 == 0));
    proposals += c.proposed;
  }
  CHECK(proposals == 3);
}

TEST_CASE("navigation: stale odometry or obstacles stop and hold; fresh data resumes") {
  NavigationCore core = StraightCore();
  core.AcceptGoal(Goal({55, 10, 5}));
  core.AcceptObstacles(Empty(10.0));
  core.AcceptOdometry(Odometry(10.0, {5, 10, 5}));
  CHECK(core.Decide(10.0).mode == NavigationMode::kPolicy);
  CHECK_FALSE(core.Watch(10.14).has_value());
  const std::optional<NavigationCommand> hold = core.Watch(10.2);
  REQUIRE(hold.has_value());
  CHECK(hold->mode == NavigationMode::kHolding);
  CHECK(hold->reason == "odometry stale: 0.2 s old (limit 0.15 s)");
  CHECK(hold->velocity_mps == Eigen::Vector3d::Zero());
  CHECK(hold->stamp_s == 10.2);
  // Fresh odometry, stale obstacles: still holding.
  core.AcceptOdometry(Odometry(10.3, {5.1, 10, 5}));
  NavigationCommand c = core.Decide(10.3);
  CHECK(c.mode == NavigationMode::kHolding);
  CHECK(c.reason == "obstacles stale: 0.3 s old (limit 0.15 s)");
  // Both fresh: flies on, with a fresh proposal.
  core.AcceptObstacles(Empty(10.4));
  core.AcceptOdometry(Odometry(10.4, {5.1, 10, 5}));
  c = core.Decide(10.4);
  CHECK(c.mode == NavigationMode::kPolicy);
  CHECK(c.proposed);
}

TEST_CASE("navigation: refused messages change nothing") {
  NavigationCore core = StraightCore();
  CHECK(core.AcceptGoal(Goal({30, 2, 10})) ==
        "goal (30, 2, 10) is inside static obstacle 'post' (clearance -1.3 m)");
  CHECK_FALSE(core.has_goal());
  CHECK(core.AcceptGoal(Goal({70, 10, 5}))
            .rfind("goal (70, 10, 5) is outside the map's flight volume", 0) == 0);
  CHECK(core.AcceptOdometry(Odometry(10.0, {kNaN, 10, 5})) == "odometry has a NaN or Inf entry");
  CHECK_FALSE(core.ReadyToDecide());
  CHECK(core.AcceptOdometry(Odometry(10.0, {5, 10, 5})).empty());
  core.Decide(10.0);
  CHECK(core.AcceptOdometry(Odometry(10.0, {5, 10, 5})) ==
        "odometry stamp 10 s is not newer than the last one (10 s)");
  CHECK_FALSE(core.ReadyToDecide());
  ObstacleSnapshot bad = Empty(10.0);
  bad.markers[0].frame_id = "odom";
  CHECK(core.AcceptObstacles(bad) ==
        "obstacles: markers[0]: frame 'odom' is not the map frame 'map'");
  CHECK_FALSE(core.tracks().has_snapshot());
  core.AcceptObstacles(Empty(10.0));
  CHECK(core.AcceptObstacles(Empty(9.9)) ==
        "obstacles: stamp 9.9 s is older than the last one (10 s)");
}

TEST_CASE("navigation: goals at a set altitude (rviz's 2D goals have z = 0)") {
  hybrid::EnvConfig env;
  NavigationConfig config;
  config.goal_altitude_m = 7.5;
  NavigationCore core(Corridor(), env, std::make_unique<hybrid::StraightController>(), std::nullopt,
                      config);
  CHECK(core.AcceptGoal(Goal({50, 10, 0})).empty());
  CHECK(core.goal() == Eigen::Vector3d(50, 10, 7.5));
  CHECK(core.AcceptGoal(Goal({30, 2, 0}))
            .rfind("goal (30, 2, 7.5) is inside static obstacle 'post'", 0) == 0);
  config.goal_altitude_m = -1;
  REQUIRE_THROWS_WITH(config.Validate("uavnav_node"),
                      "uavnav_node: goal_altitude: must be a finite number >= 0, got -1");
}

TEST_CASE("navigation: holds at the goal until a new goal") {
  NavigationCore core = StraightCore();
  core.AcceptGoal(Goal({55, 10, 5}));
  core.AcceptObstacles(Empty(1.0));
  core.AcceptOdometry(Odometry(1.0, {54.2, 10, 5}));
  NavigationCommand c = core.Decide(1.0);
  CHECK(c.mode == NavigationMode::kGoalReached);
  CHECK(c.velocity_mps == Eigen::Vector3d::Zero());
  core.AcceptObstacles(Empty(1.1));
  core.AcceptOdometry(Odometry(1.1, {53, 10, 5}));  // drifted: the mission is still done
  CHECK(core.Decide(1.1).mode == NavigationMode::kGoalReached);
  core.AcceptGoal(Goal({5, 10, 5}));
  core.AcceptObstacles(Empty(1.2));
  core.AcceptOdometry(Odometry(1.2, {53, 10, 5}));
  c = core.Decide(1.2);
  CHECK(c.mode == NavigationMode::kPolicy);
  CHECK(c.velocity_mps.x() == Approx(-1.5));
  CHECK(core.missions() == 2);
}

TEST_CASE("navigation: a non-finite command holds without a supervisor, triggers it with one") {
  hybrid::EnvConfig env;
  NavigationCore bare(Corridor(), env, std::make_unique<NanController>(), std::nullopt,
                      NavigationConfig{});
  bare.AcceptGoal(Goal({55, 10, 5}));
  bare.AcceptObstacles(Empty(1.0));
  bare.AcceptOdometry(Odometry(1.0, {5, 10, 5}));
  NavigationCommand c = bare.Decide(1.0);
  CHECK(c.mode == NavigationMode::kHolding);
  CHECK(c.reason == "the controller's command is not finite");
  CHECK(c.velocity_mps == Eigen::Vector3d::Zero());
  NavigationCore supervised(Corridor(), env, std::make_unique<NanController>(),
                            hybrid::SupervisorConfig{}, NavigationConfig{});
  supervised.AcceptGoal(Goal({55, 10, 5}));
  supervised.AcceptObstacles(Empty(1.0));
  supervised.AcceptOdometry(Odometry(1.0, {5, 10, 5}));
  c = supervised.Decide(1.0);
  CHECK(c.mode == NavigationMode::kEmergency);
  CHECK(c.decision.trigger == hybrid::Trigger::kNonFiniteAction);
  CHECK(c.emergency_limits);
  CHECK(c.velocity_mps.allFinite());
}

TEST_CASE("navigation: synchronous decisions wait for the snapshot of the odometry's stamp") {
  hybrid::EnvConfig env;
  NavigationConfig config;
  config.synchronous = true;
  NavigationCore core(Corridor(), env, std::make_unique<hybrid::StraightController>(), std::nullopt,
                      config);
  core.AcceptGoal(Goal({55, 10, 5}));
  core.AcceptObstacles(Empty(1.0));
  core.AcceptOdometry(Odometry(1.1, {5, 10, 5}));
  CHECK_FALSE(core.ReadyToDecide());
  core.AcceptObstacles(Empty(1.1));
  CHECK(core.ReadyToDecide());
  CHECK_FALSE(core.Watch(5.0).has_value());  // stale, but a lockstep simulator waits for it
  CHECK(core.Decide(5.0).mode == NavigationMode::kHolding);
}

// One mission flown in-process and through the two cores, as the ROS nodes fly it in lockstep.
void CheckSameFlight(const std::string& scenario_file, uint64_t seed) {
  const std::string source = UAVNAV_SOURCE_DIR;
  const std::string checkpoint = source + "/models/navigator_sac.ckpt";
  auto scenario =
      std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(scenario_file));
  hybrid::EnvConfig env = hybrid::LoadEnvConfig(source + "/configs/env/navigator.yaml");
  const hybrid::SupervisorConfig supervisor;

  hybrid::EnvConfig reference_env = env;
  hybrid::FlightStack stack(hybrid::MakeController("", checkpoint, scenario, &reference_env),
                            supervisor);
  hybrid::UavNavEnv in_process(scenario, reference_env);
  in_process.Reset(seed);
  hybrid::ResetFlight(in_process, stack, seed);
  while (in_process.running()) hybrid::FlyDecision(in_process, stack);

  hybrid::EnvConfig node_env = env;
  auto controller = hybrid::MakeController("", checkpoint, scenario, &node_env);
  NavigationConfig config;
  config.synchronous = true;
  config.seed = seed;
  NavigationCore node(LoadFlightMap(scenario_file, seed), node_env, std::move(controller),
                      supervisor, config);
  SimulationCore sim(scenario, node_env);
  sim.Reset(seed);
  const FrameNames frames;
  REQUIRE(node.AcceptGoal(sim.Goal(frames, 0)).empty());
  int emergency = 0;
  while (sim.running()) {
    const double stamp = 1000.0 + sim.time_s();
    REQUIRE(node.AcceptObstacles(sim.Obstacles(frames, stamp)).empty());
    REQUIRE(node.AcceptOdometry(sim.Odometry(frames, stamp)).empty());
    REQUIRE(node.ReadyToDecide());
    const NavigationCommand c = node.Decide(stamp);
    REQUIRE((c.mode == NavigationMode::kPolicy || c.mode == NavigationMode::kEmergency));
    emergency += c.emergency_limits;
    sim.Step(c.velocity_mps, c.emergency_limits);
  }
  INFO("seed " << seed << ": " << hybrid::ToString(in_process.episode_info().outcome) << " in "
               << in_process.episode_info().time_s << " s, " << emergency << " supervised steps");
  CHECK(sim.info().outcome == in_process.episode_info().outcome);
  CHECK(sim.info().time_s == in_process.episode_info().time_s);
  CHECK(sim.env().position() == in_process.position());
  CHECK(sim.info().min_clearance_m == in_process.episode_info().min_clearance_m);
}

TEST_CASE("navigation: the loop through the cores flies the in-process missions bit for bit") {
  const std::string missions =
      std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/missions_test.yaml";
  CheckSameFlight(missions, 1000000);
  CheckSameFlight(missions, 1000013);
  CheckSameFlight(std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml", 1000000);
}

}  // namespace
}  // namespace uavnav::ros
