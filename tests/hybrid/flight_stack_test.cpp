// The flight stack (DESIGN §13): it decides from a PerceivedState only, and the simulator's
// loop through it is the loop that existed before it (bit for bit).
#include "uavnav/hybrid/flight_stack.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "../same_bits.h"
#include "uavnav/hybrid/baseline_controllers.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/guided_controller.h"
#include "uavnav/hybrid/guided_env.h"
#include "uavnav/hybrid/policy_controller.h"
#include "uavnav/hybrid/simulated_flight.h"

namespace uavnav::hybrid {
namespace {

std::shared_ptr<const geometry::Scenario> Scene(const std::string& file) {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/" + file));
}

EnvConfig NavigatorEnv() {
  return LoadEnvConfig(std::string(UAVNAV_SOURCE_DIR) + "/configs/env/navigator.yaml");
}

std::string Model(const std::string& name) {
  return std::string(UAVNAV_SOURCE_DIR) + "/models/" + name;
}

void CheckSameInfo(const EpisodeInfo& a, const EpisodeInfo& b) {
  CHECK(a.outcome == b.outcome);
  CHECK(a.steps == b.steps);
  CHECK(testing::SameBits(a.episode_return, b.episode_return));
  CHECK(testing::SameBits(a.path_length_m, b.path_length_m));
  CHECK(testing::SameBits(a.min_clearance_m, b.min_clearance_m));
  CHECK(a.supervisor_interventions == b.supervisor_interventions);
  CHECK(a.supervised_steps == b.supervised_steps);
}

// Flies at full speed straight at whatever goal it is given, climbing or descending: blind to
// obstacles, so that only the goal it is handed decides where it goes.
class GoalSeeker : public Controller {
 public:
  std::string name() const override { return "goal_seeker"; }
  policy::Action Act(const ControlInput& input) override {
    return input.ToAction(input.context.policy_limits.velocity.FullSpeedAlong(
        input.state.goal - input.state.position));
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<GoalSeeker>(); }
};

}  // namespace

TEST_CASE("FillNearest from the map and the tracks gives the simulator's nearest lists",
          "[flight_stack]") {
  for (const ObservationType type : {ObservationType::kExtended27, ObservationType::kEgocentric}) {
    EnvConfig config = NavigatorEnv();
    config.observation = type;
    UavNavEnv env(Scene("missions_test.yaml"), config);
    int compared = 0;
    for (uint64_t seed = 1000000; seed < 1000006; ++seed) {
      env.Reset(seed);
      StraightController straight;
      ResetIn(straight, env, seed);
      policy::Observation obs = env.CurrentObservation();
      while (env.running()) {
        const PerceivedState& truth = env.perception();
        // What a ROS node would have: own state, map, tracks; the lists computed from them.
        PerceivedState rebuilt;
        rebuilt.position = truth.position;
        rebuilt.map = truth.map;
        rebuilt.tracks = truth.tracks;
        FillNearest(&rebuilt, ReadsRays(type));
        REQUIRE(rebuilt.num_closest == truth.num_closest);
        REQUIRE(rebuilt.num_nearest == truth.num_nearest);
        CHECK(testing::SameBits(rebuilt.min_clearance_m, truth.min_clearance_m));
        for (int k = 0; k < truth.num_closest; ++k) {
          CHECK(rebuilt.closest[k].obstacle == truth.closest[k].obstacle);
          CHECK(testing::SameBits(rebuilt.closest[k].distance_m, truth.closest[k].distance_m));
        }
        for (int k = 0; k < truth.num_nearest; ++k) {
          CHECK(rebuilt.nearest[k].obstacle == truth.nearest[k].obstacle);
          CHECK(testing::SameVector(rebuilt.nearest[k].nearest_point,
                                    truth.nearest[k].nearest_point));
          CHECK(testing::SameVector(rebuilt.nearest[k].velocity, truth.nearest[k].velocity));
        }
        ++compared;
        obs = env.Step(ActIn(straight, env, obs)).observation;
      }
    }
    CHECK(compared > 100);
  }
}

TEST_CASE("An episode flown through the stack is the env loop's, bit for bit", "[flight_stack]") {
  const auto scene = Scene("missions_test.yaml");
  const EnvConfig config = NavigatorEnv();
  for (const bool supervised : {false, true}) {
    INFO("supervisor " << supervised);
    UavNavEnv direct_env(scene, config), stack_env(scene, config);
    PolicyController direct(Model("navigator_sac.ckpt"));
    std::optional<SupervisorConfig> supervisor;
    if (supervised) supervisor = SupervisorConfig{};
    FlightStack stack(std::make_unique<PolicyController>(Model("navigator_sac.ckpt")), supervisor);
    SafetySupervisor direct_supervisor{SupervisorConfig{}};
    for (uint64_t seed = 1000000; seed < 1000010; ++seed) {
      policy::Observation obs = direct_env.Reset(seed);
      ResetIn(direct, direct_env, seed);
      direct_supervisor.Reset();
      stack_env.Reset(seed);
      ResetFlight(stack_env, stack, seed);
      while (direct_env.running()) {
        REQUIRE(stack_env.running());
        const policy::Action a = ActIn(direct, direct_env, obs);
        const policy::Observation decided_on = obs;
        obs = supervised ? SupervisedStep(direct_env, direct_supervisor, a).observation
                         : direct_env.Step(a).observation;
        FlyDecision(stack_env, stack);
        // The stack wrote the observation it decided on from the perceived state.
        CHECK(stack.observation() == decided_on);
      }
      CHECK_FALSE(stack_env.running());
      CheckSameInfo(direct_env.episode_info(), stack_env.episode_info());
    }
  }
}

TEST_CASE("The stack decides from what it is told, not from the simulator", "[flight_stack]") {
  // A map with one static box far away and one moving sphere whose track the test invents: the
  // supervisor reacts to the track, wherever the scenario's trajectory puts the sphere.
  const auto scene = std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: told\nstart: [10, 30, 10]\ngoal: [50, 30, 10]\n"
      "static_obstacles:\n  - {name: far, shape: box, size: [2, 2, 2], position: [55, 5, 5]}\n"
      "dynamic_obstacles:\n  - name: crosser\n    shape: sphere\n    radius: 1.0\n"
      "    trajectory: {type: circular, center: [30, 50, 10], radius: 3, angular_speed: 0.2}\n",
      "told"));
  geometry::World map(scene, 0.3);
  const EnvConfig config = NavigatorEnv();
  const FlightContext context = FlightContext::For(config, *scene);
  PerceivedState state;
  state.position = {20, 30, 10};
  state.velocity = {1.5, 0, 0};
  state.goal = scene->goal();
  state.map = &map;
  const int crosser = scene->dynamic_index(0);
  FlightStack stack(std::make_unique<StraightController>(), SupervisorConfig{});

  SECTION("no track near: the straight flyer's command is flown") {
    state.tracks = {{crosser, Eigen::Vector3d(30, 50, 10), Eigen::Vector3d::Zero(), 0.0}};
    FillNearest(&state, true);
    stack.Reset(context, state, 1);
    const FlightCommand c = stack.Decide(state);
    CHECK_FALSE(c.decision.supervising());
    CHECK(c.velocity_mps.x() == Approx(1.5));
  }
  SECTION("a track 1.2 m ahead: the supervisor takes over, away from it") {
    state.tracks = {{crosser, Eigen::Vector3d(22.5, 30, 10), Eigen::Vector3d::Zero(), 0.0}};
    FillNearest(&state, true);
    REQUIRE(state.min_clearance_m == Approx(2.5 - 1.0 - 0.3));
    stack.Reset(context, state, 1);
    const FlightCommand c = stack.Decide(state);
    CHECK(c.decision.trigger == Trigger::kClearance);
    CHECK(c.velocity_mps.x() <= 0.0);  // no maneuver flies into the sphere ahead
    CHECK(c.limits.max_accel_mps2 == context.emergency_limits.max_accel_mps2);
  }
}

namespace {
// A wall across the straight line from (10, 30, 5) to (50, 30, 5), with a gap at one end.
std::shared_ptr<const geometry::Scenario> WallScene() {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: wall\nbounds: {min: [0, 0, 0], max: [60, 60, 20]}\nstart: [10, 30, 5]\n"
      "goal: [50, 30, 5]\nstatic_obstacles:\n"
      "  - {name: wall, shape: box, size: [2, 44, 20], position: [30, 38, 10]}\n",
      "wall"));
}
}  // namespace

TEST_CASE("Guidance hands the controller the route's look-ahead point as its goal",
          "[flight_stack][guided]") {
  // A wall across the straight line with a gap at one end: the route goes through the gap.
  const auto scene = WallScene();
  EnvConfig config = NavigatorEnv();
  UavNavEnv env(scene, config);
  GuidanceConfig guidance = GuidanceConfig::For(config);
  GuidedController guided(std::make_unique<GoalSeeker>(), guidance);
  env.Reset(0);
  ResetIn(guided, env, 0);
  REQUIRE(guided.route().size() >= 3);  // around the wall's end, not straight through
  double lowest_y = 1e9;
  policy::Observation obs = env.CurrentObservation();
  while (env.running()) {
    obs = env.Step(ActIn(guided, env, obs)).observation;
    lowest_y = std::min(lowest_y, env.position().y());
  }
  // Alone the seeker hits the wall; guided, it goes round its end (y < 16) to the goal.
  CHECK(env.episode_info().outcome == Outcome::kSuccess);
  CHECK(lowest_y < 16.0);
  CHECK(guided.plans() >= 1);
  // The same seeker without the route flies into the wall.
  GoalSeeker alone;
  env.Reset(0);
  ResetIn(alone, env, 0);
  obs = env.CurrentObservation();
  while (env.running()) obs = env.Step(ActIn(alone, env, obs)).observation;
  CHECK(env.episode_info().outcome == Outcome::kCollision);
  // A second flight of the same mission on the same map reuses the first route, equal to a
  // fresh controller's plan; another start plans anew.
  const planning::Path first = guided.route();
  env.Reset(1);
  ResetIn(guided, env, 1);
  CHECK(guided.plans() == 1);
  GuidedController fresh(std::make_unique<GoalSeeker>(), guidance);
  ResetIn(fresh, env, 1);
  REQUIRE(fresh.route().size() == first.size());
  for (size_t k = 0; k < first.size(); ++k) {
    CHECK(testing::SameVector(guided.route()[k], fresh.route()[k]));
    CHECK(testing::SameVector(first[k], fresh.route()[k]));
  }
  const auto moved = std::make_shared<const geometry::Scenario>(
      scene->WithMission(Eigen::Vector3d(10, 20, 5), std::nullopt));
  UavNavEnv other(moved, config);
  other.Reset(0);
  ResetIn(guided, other, 0);
  CHECK(guided.route().front().isApprox(Eigen::Vector3d(10, 20, 5)));
  CHECK_THROWS_WITH(GuidedController(nullptr, guidance),
                    "GuidedController: inner: must not be null");
  guidance.lookahead_m = 0;
  CHECK_THROWS_WITH(GuidedController(std::make_unique<StraightController>(), guidance),
                    "GuidanceConfig: lookahead_m: must be a finite number > 0, got 0.000000");
}

TEST_CASE("Guidance looks nearer by the static obstacles and farther in the open",
          "[flight_stack][guided]") {
  // Open at the start, the wall's end 2-8 m off mid-way.
  const auto scene = WallScene();
  const EnvConfig config = NavigatorEnv();
  UavNavEnv env(scene, config);
  const GuidanceConfig guidance = GuidanceConfig::For(config);
  REQUIRE(guidance.grid_route);
  GuidedController guided(std::make_unique<GoalSeeker>(), guidance);
  env.Reset(0);
  ResetIn(guided, env, 0);
  const planning::Path route = guided.route();
  const double length = planning::PathLength(route);
  int open = 0, near = 0;
  policy::Observation obs = env.CurrentObservation();
  while (env.running()) {
    const PerceivedState& state = env.perception();
    guided.Guide(state);
    const Eigen::Vector3d handed = guided.guided_state().goal;
    const double clearance = env.world().MinStaticClearance(state.position);
    const double progress = planning::ProjectOntoPath(route, state.position, 0.0, length);
    const double left = length - progress;
    if (left > guidance.extend_goal_m + 1.0 && clearance >= guidance.extend_clearance_m) {
      // In the open: towards the point lookahead_m ahead, extend_goal_m away.
      ++open;
      const Eigen::Vector3d ahead = planning::PathPointAt(route, progress + guidance.lookahead_m);
      CHECK((handed - state.position).norm() == Approx(guidance.extend_goal_m).margin(0.5));
      CHECK((handed - state.position).normalized().dot((ahead - state.position).normalized()) >
            0.99);
    } else if (left > guidance.lookahead_m + 1.0 && clearance < guidance.lookahead_m) {
      // By the wall: the route's point at the clearance ahead (at least lookahead_min_m).
      ++near;
      const double lookahead = std::max(clearance, guidance.lookahead_min_m);
      CHECK(handed.isApprox(planning::PathPointAt(route, progress + lookahead), 0.05));
    }
    obs = env.Step(ActIn(guided, env, obs)).observation;
  }
  CHECK(env.episode_info().outcome == Outcome::kSuccess);
  CHECK(open > 5);
  CHECK(near > 5);
}

namespace {
// Holds still: guidance sees its progress stall.
class Hover : public Controller {
 public:
  std::string name() const override { return "hover"; }
  policy::Action Act(const ControlInput& input) override {
    return input.ToAction(Eigen::Vector3d::Zero());
  }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<Hover>(); }
};
}  // namespace

TEST_CASE("A stalled flight's next grid route keeps clear of where it could not go",
          "[flight_stack][guided]") {
  const auto scene = std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: open\nbounds: {min: [0, 0, 0], max: [60, 60, 20]}\nstart: [10, 30, 5]\n"
      "goal: [50, 30, 5]\n",
      "open"));
  const EnvConfig config = NavigatorEnv();
  UavNavEnv env(scene, config);
  const GuidanceConfig guidance = GuidanceConfig::For(config);
  GuidedController guided(std::make_unique<Hover>(), guidance);
  env.Reset(0);
  ResetIn(guided, env, 0);
  const planning::Path first = guided.route();
  // With no obstacle the route is the straight line.
  REQUIRE(first.size() == 2);
  // The point the hovering UAV was to fly to when the first stall is seen.
  const Eigen::Vector3d blocked = planning::PathPointAt(first, guidance.lookahead_m);
  policy::Observation obs = env.CurrentObservation();
  while (env.running() && guided.plans() < 2) obs = env.Step(ActIn(guided, env, obs)).observation;
  REQUIRE(guided.plans() == 2);
  CHECK(env.time() >= guidance.stall_time_s - 1e-9);
  // The second route goes round a sphere of stall_avoid_radius_m about that point.
  const planning::Path second = guided.route();
  CHECK(second.size() > 2);
  double least = 1e9;
  for (const Eigen::Vector3d& p : planning::SamplePath(second, 0.05))
    least = std::min(least, (p - blocked).norm());
  CHECK(least >= guidance.stall_avoid_radius_m + config.uav_radius_m +
                     guidance.grid.safety_distance_m - 1e-6);
  CHECK(second.back() == first.back());
  // Without the marks (stall_avoid_radius_m = 0) the replan is the straight line again.
  GuidanceConfig plain = guidance;
  plain.stall_avoid_radius_m = 0;
  GuidedController again(std::make_unique<Hover>(), plain);
  env.Reset(0);
  ResetIn(again, env, 0);
  obs = env.CurrentObservation();
  while (env.running() && again.plans() < 2) obs = env.Step(ActIn(again, env, obs)).observation;
  REQUIRE(again.plans() == 2);
  CHECK(again.route().size() == 2);
}

namespace {
// Flies one world velocity, whatever it sees.
class Push : public Controller {
 public:
  explicit Push(const Eigen::Vector3d& velocity) : velocity_(velocity) {}
  std::string name() const override { return "push"; }
  policy::Action Act(const ControlInput& input) override { return input.ToAction(velocity_); }
  std::unique_ptr<Controller> Clone() const override { return std::make_unique<Push>(velocity_); }

 private:
  Eigen::Vector3d velocity_;
};
}  // namespace

TEST_CASE("The clearance filter stops the approach to a wall at keep_clearance_m",
          "[flight_stack][guided]") {
  // A wall across the whole map, faces at x = 29 and 31: the UAV sphere's clearance to it is
  // 29 - x - 0.3 in closed form. The inner controller flies at it and along it.
  const auto scene = std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: wall\nbounds: {min: [0, 0, 0], max: [60, 200, 20]}\nstart: [10, 20, 5]\n"
      "goal: [50, 20, 5]\nstatic_obstacles:\n"
      "  - {name: wall, shape: box, size: [2, 200, 20], position: [30, 100, 10]}\n",
      "wall"));
  const EnvConfig config = NavigatorEnv();
  const Eigen::Vector3d push(1.5, 0.5, 0.0);
  const auto fly = [&](double keep, double* least, double* final_clearance, double* y_rate) {
    GuidanceConfig guidance = GuidanceConfig::For(config);
    guidance.keep_clearance_m = keep;
    GuidedController guided(std::make_unique<Push>(push), guidance);
    UavNavEnv env(scene, config);
    env.Reset(0);
    ResetIn(guided, env, 0);
    *least = 1e9;
    policy::Observation obs = env.CurrentObservation();
    while (env.running() && env.time() < 60.0) {
      obs = env.Step(ActIn(guided, env, obs)).observation;
      const double clearance = 29.0 - env.position().x() - config.uav_radius_m;
      REQUIRE(env.world().MinStaticClearance(env.position()) == Approx(clearance).margin(1e-9));
      *least = std::min(*least, clearance);
      *final_clearance = clearance;
    }
    *y_rate = (env.position().y() - 20.0) / env.time();
    return env.episode_info().outcome;
  };
  double least = 0, last = 0, y_rate = 0;
  // Unfiltered, into the wall.
  CHECK(fly(0.0, &least, &last, &y_rate) == Outcome::kCollision);
  for (const double keep : {2.2, 3.0}) {
    CAPTURE(keep);
    fly(keep, &least, &last, &y_rate);
    // Stopped at the bound: below it only by what a 0.5 s decision at the acceleration limit
    // overshoots, and settled on it.
    CHECK(least > keep - 0.25);
    CHECK(last == Approx(keep).margin(0.1));
    // Along the wall the command is untouched: 0.5 m/s all the way.
    CHECK(y_rate == Approx(0.5).epsilon(0.05));
  }
  // A goal 1.5 m from the wall stays reachable: the bound falls to the goal's clearance there.
  const auto near_goal = std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: wall\nbounds: {min: [0, 0, 0], max: [60, 200, 20]}\nstart: [10, 20, 5]\n"
      "goal: [27.2, 20, 5]\nstatic_obstacles:\n"
      "  - {name: wall, shape: box, size: [2, 200, 20], position: [30, 100, 10]}\n",
      "near goal"));
  UavNavEnv env(near_goal, config);
  GuidedController seeker(std::make_unique<GoalSeeker>(), GuidanceConfig::For(config));
  REQUIRE(GuidanceConfig::For(config).keep_clearance_m > 1.5 + config.success_radius_m);
  env.Reset(0);
  ResetIn(seeker, env, 0);
  policy::Observation obs = env.CurrentObservation();
  while (env.running()) obs = env.Step(ActIn(seeker, env, obs)).observation;
  CHECK(env.episode_info().outcome == Outcome::kSuccess);
}

TEST_CASE("A start walled in nearer than the route's clearance gets the fallback route",
          "[flight_stack][guided]") {
  // A corridor 5.2 m wide (faces at y = 27.4 and 32.6; the UAV sphere's clearance 2.3 m at its
  // middle) from the map's edge to x = 40, the goal in the open beyond it. (A lattice move's
  // midpoint check needs a quarter of the 1 m spacing more than the route's clearance.)
  const auto scene = std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: corridor\nbounds: {min: [0, 0, 0], max: [60, 60, 20]}\nstart: [10, 30, 5]\n"
      "goal: [50, 30, 5]\nstatic_obstacles:\n"
      "  - {name: south, shape: box, size: [40, 1, 20], position: [20, 26.9, 10]}\n"
      "  - {name: north, shape: box, size: [40, 1, 20], position: [20, 33.1, 10]}\n",
      "corridor"));
  const EnvConfig config = NavigatorEnv();
  const GuidanceConfig guidance = GuidanceConfig::For(config);
  REQUIRE(guidance.grid.safety_distance_m > 2.3);
  REQUIRE(guidance.grid_fallback_clearance_m + 0.25 < 2.3);
  planning::GridRouteConfig grid = guidance.grid;
  CHECK_FALSE(planning::GridRoutePlanner(scene, grid).Plan(scene->start(), scene->goal()).found());
  UavNavEnv env(scene, config);
  GuidedController guided(std::make_unique<GoalSeeker>(), guidance);
  env.Reset(0);
  ResetIn(guided, env, 0);
  REQUIRE(guided.route().size() >= 2);
  for (const Eigen::Vector3d& p : planning::SamplePath(guided.route(), 0.05)) {
    CHECK(env.world().MinStaticClearance(p) >= guidance.grid_fallback_clearance_m - 1e-6);
  }
  policy::Observation obs = env.CurrentObservation();
  double least = 1e9;
  while (env.running()) {
    obs = env.Step(ActIn(guided, env, obs)).observation;
    least = std::min(least, env.world().MinStaticClearance(env.position()));
  }
  CHECK(env.episode_info().outcome == Outcome::kSuccess);
  CHECK(least > 2.0);
  // Without the fallback the flight is unguided (no route).
  GuidanceConfig none = guidance;
  none.grid_fallback_clearance_m = 0;
  GuidedController unguided(std::make_unique<GoalSeeker>(), none);
  env.Reset(0);
  ResetIn(unguided, env, 0);
  CHECK(unguided.route().empty());
}

TEST_CASE("GuidanceConfig errors name the field", "[flight_stack][guided]") {
  const auto bad = [](auto edit, const char* message) {
    GuidanceConfig config = GuidanceConfig::For(NavigatorEnv());
    edit(config);
    CHECK_THROWS_WITH(GuidedController(std::make_unique<StraightController>(), config),
                      Catch::Contains(message));
  };
  bad([](GuidanceConfig& c) { c.lookahead_min_m = -1; },
      "lookahead_min_m: must be a finite number >= 0");
  bad([](GuidanceConfig& c) { c.lookahead_min_m = 9; }, "lookahead_min_m: must be <= lookahead_m");
  bad([](GuidanceConfig& c) { c.extend_goal_m = NAN; }, "extend_goal_m");
  bad([](GuidanceConfig& c) { c.stall_avoid_radius_m = -2; }, "stall_avoid_radius_m");
  bad([](GuidanceConfig& c) { c.coarse_resolution_m = 0; }, "coarse_resolution_m");
  bad([](GuidanceConfig& c) { c.grid.resolution_m = 0; }, "GuidanceConfig: grid: resolution_m");
  bad([](GuidanceConfig& c) { c.keep_clearance_m = -1; }, "keep_clearance_m");
  bad([](GuidanceConfig& c) { c.keep_rate_per_s = 0; }, "keep_rate_per_s: must be a finite number > 0");
  bad([](GuidanceConfig& c) { c.grid_fallback_clearance_m = NAN; }, "grid_fallback_clearance_m");
}

TEST_CASE("A policy trained in GuidedEnv sees what it sees when flown guided",
          "[flight_stack][guided]") {
  // The navigator policy flown guided (GuidedController around it) and the same policy acting
  // on GuidedEnv's observations: the same observations, the same episode, bit for bit.
  const auto scene = Scene("missions_train.yaml");
  const EnvConfig config = NavigatorEnv();
  const GuidanceConfig guidance = GuidanceConfig::For(config);
  PolicyController reference(Model("navigator_sac.ckpt"));
  for (const uint64_t seed : {500000ull, 500013ull}) {
    UavNavEnv flown_env(scene, config);
    GuidedController guided(std::make_unique<PolicyController>(Model("navigator_sac.ckpt")),
                            guidance);
    flown_env.Reset(seed);
    ResetIn(guided, flown_env, seed);
    policy::Observation obs = flown_env.CurrentObservation();
    std::vector<policy::Observation> flown_observations;
    while (flown_env.running()) {
      const policy::Action action = ActIn(guided, flown_env, obs);
      flown_observations.push_back(guided.observation());
      obs = flown_env.Step(action).observation;
    }

    UavNavEnv trained_env(scene, config);
    GuidedEnv trained(&trained_env, guidance);
    policy::Observation seen = trained.Reset(seed);
    ResetIn(reference, trained_env, seed);
    size_t step = 0;
    for (;;) {
      REQUIRE(step < flown_observations.size());
      CHECK(seen == flown_observations[step]);
      const policy::Action action = reference.Act(ControlInput{trained.guidance().guided_state(),
                                                               trained_env.flight_context(),
                                                               trained.guidance().frame(), seen});
      const policy::StepResult r = trained.Step(action);
      ++step;
      if (r.terminated || r.truncated) break;
      seen = r.observation;
    }
    CHECK(step == flown_observations.size());
    CheckSameInfo(trained_env.episode_info(), flown_env.episode_info());
  }
  UavNavEnv env(scene, config);
  CHECK_THROWS_WITH(GuidedEnv(nullptr, guidance), "GuidedEnv: env: must not be null");
  GuidedEnv wrapped(&env, guidance);
  wrapped.Reset(0);
  CHECK_THROWS_WITH(wrapped.Step(policy::Action::Zero(2)),
                    "GuidedEnv::Step: action must have 3 entries, got 2");
}

}  // namespace uavnav::hybrid
