// The safety supervisor in constructed encounters where the unsupervised straight-line flyer
// collides, plus the trigger threshold, hysteresis, NaN actions and the counts.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/simulated_flight.h"

namespace uavnav::hybrid {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const geometry::Scenario> Scene(const std::string& start, const std::string& goal,
                                                const std::string& obstacles) {
  const std::string yaml = "name: encounter\nstart: " + start + "\ngoal: " + goal + "\n" + obstacles;
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(yaml, "encounter"));
}

// A sphere moving at `speed` m/s through `point` at time `t_meet` in direction `dir_deg`
// (in the xy plane, 0 = +x), along a circle of 1 km radius: straight to within 1 cm over 20 m.
std::string Mover(const std::string& name, double radius, double x, double y, double z,
                  double dir_deg, double speed, double t_meet) {
  const double big = 1000.0, w = speed / big;
  const double heading = dir_deg * kPi / 180.0;
  // The circle's tangent (-sin th, cos th) equals the heading at th = heading - pi/2.
  const double theta = heading - kPi / 2 + 2 * kPi;
  const double cx = x - big * std::cos(theta), cy = y - big * std::sin(theta);
  const double phase = theta / w - t_meet;
  char buffer[512];
  std::snprintf(buffer, sizeof(buffer),
                "  - {name: %s, shape: sphere, radius: %.17g, trajectory: {type: circular, "
                "center: [%.17g, %.17g, %.17g], radius: %.17g, angular_speed: %.17g, phase: %.17g}}\n",
                name.c_str(), radius, cx, cy, z, big, w, phase);
  return buffer;
}

struct EpisodeTrace {
  Outcome outcome = Outcome::kRunning;
  double min_clearance = INFINITY;
  double min_altitude = INFINITY;
  std::vector<SupervisorDecision> decisions;
  std::vector<double> clearance_before;  // env.min_clearance() when each decision was made
  EpisodeInfo info;
};

EpisodeTrace Fly(std::shared_ptr<const geometry::Scenario> scene, Controller& controller,
                 SafetySupervisor* supervisor, EnvConfig config = EnvConfig{}) {
  UavNavEnv env(scene, config);
  policy::Observation obs = env.Reset(0);
  hybrid::ResetIn(controller, env, 0);
  if (supervisor) supervisor->Reset();
  EpisodeTrace trace;
  trace.min_clearance = env.min_clearance();
  while (env.running()) {
    const policy::Action action = hybrid::ActIn(controller, env, obs);
    policy::StepResult r;
    if (supervisor) {
      SupervisorDecision d;
      trace.clearance_before.push_back(env.min_clearance());
      r = hybrid::SupervisedStep(env, *supervisor, action, &d);
      trace.decisions.push_back(d);
    } else {
      r = env.Step(action);
    }
    obs = r.observation;
    trace.min_clearance = std::min(trace.min_clearance, env.min_clearance());
    trace.min_altitude = std::min(trace.min_altitude, env.position().z());
  }
  trace.outcome = env.episode_info().outcome;
  trace.info = env.episode_info();
  return trace;
}

int CountManeuver(const EpisodeTrace& t, Maneuver m) {
  int n = 0;
  for (const auto& d : t.decisions) n += d.supervising() && d.maneuver == m;
  return n;
}

struct Encounter {
  std::string name;
  std::shared_ptr<const geometry::Scenario> scene;
  bool expect_goal;  // the obstacle moves out of the way once dodged
};

std::vector<Encounter> Encounters() {
  // The UAV starts at (10, 30, 5) and flies +x at up to 1.5 m/s: x(t) ≈ 9.72 + 1.5 t.
  const std::string start = "[10, 30, 5]", goal = "[50, 30, 5]";
  return {
      {"static pillar dead ahead",
       Scene(start, goal,
             "static_obstacles:\n  - {name: pillar, shape: cylinder, radius: 2, height: 30, "
             "position: [25, 30, 15]}\n"),
       false},
      {"sphere head-on at 1.5 m/s",
       Scene(start, goal, "dynamic_obstacles:\n" + Mover("oncoming", 1.5, 27.0, 30, 5, 180, 1.5, 11.5)),
       true},
      {"sphere crossing from the side",
       Scene(start, goal, "dynamic_obstacles:\n" + Mover("crossing", 1.5, 25.0, 30, 5, -90, 1.0, 10.2)),
       true},
      {"sphere dropping from above",
       Scene(start, goal,
             "dynamic_obstacles:\n  - {name: dropping, shape: sphere, radius: 1.5, trajectory: "
             "{type: vertical, center: [25, 30, 5], amplitude: 10, angular_speed: 0.1, "
             "phase: 21.216}}\n"),
       true},
  };
}

TEST_CASE("Unsupervised, the straight flyer collides in every encounter", "[supervisor]") {
  for (const Encounter& e : Encounters()) {
    INFO(e.name);
    StraightController straight;
    const EpisodeTrace t = Fly(e.scene, straight, nullptr);
    CHECK(t.outcome == Outcome::kCollision);
    CHECK(t.min_clearance <= 0.0);
  }
}

TEST_CASE("Supervised, it keeps clearance > 0 and reaches the goal once the way clears",
          "[supervisor]") {
  for (const Encounter& e : Encounters()) {
    INFO(e.name);
    StraightController straight;
    SafetySupervisor supervisor{SupervisorConfig{}};
    const EpisodeTrace t = Fly(e.scene, straight, &supervisor);
    CHECK(t.min_clearance > 0.0);
    CHECK(t.outcome != Outcome::kCollision);
    if (e.expect_goal) CHECK(t.outcome == Outcome::kSuccess);
    CHECK(t.info.supervisor_interventions >= 1);
    CHECK(supervisor.stats().fallbacks == 0);
  }
}

TEST_CASE("Near the altitude floor with an obstacle below, dive is never chosen", "[supervisor]") {
  // UAV at 0.8 m; a sphere centred at ground level rolls at it head-on.
  const auto scene = Scene("[10, 30, 0.8]", "[50, 30, 0.8]",
                           "dynamic_obstacles:\n" + Mover("low", 1.5, 26.0, 30, 0.0, 180, 1.5, 11.0));
  StraightController straight;
  CHECK(Fly(scene, straight, nullptr).outcome == Outcome::kCollision);
  SafetySupervisor supervisor{SupervisorConfig{}};
  const EpisodeTrace t = Fly(scene, straight, &supervisor);
  CHECK(t.min_clearance > 0.0);
  CHECK(t.info.supervisor_interventions >= 1);
  CHECK(CountManeuver(t, Maneuver::kDive) == 0);
  CHECK(t.min_altitude >= 0.5);
}

TEST_CASE("On the altitude floor under a descending box, it slides away, not up into it",
          "[supervisor]") {
  // The UAV flies along the floor (z = 0.5 m, its top at 0.8 m); a box drops toward it and
  // turns back with its bottom at 2.5 - 0.8125 = 1.6875 m, so the straight flyer passes under
  // it. The threat is above: every maneuver but climb points down, into the floor, and their
  // paths leave the volume. Flying only the one that stays inside, the supervisor climbed into
  // the box (large_test episode 1000043, potential_field+supervisor); the turns, clamped to the
  // floor as the vehicle is, slide out from under it.
  const auto scene = Scene("[10, 30, 0.5]", "[50, 30, 0.5]",
                           "dynamic_obstacles:\n  - {name: dropping, shape: box, size: [1.75, "
                           "2.125, 1.625], trajectory: {type: vertical, center: [25, 30, 4.625], "
                           "amplitude: 2.125, angular_speed: 0.6, phase: 6.5}}\n");
  StraightController straight;
  const EpisodeTrace alone = Fly(scene, straight, nullptr);
  CHECK(alone.outcome == Outcome::kSuccess);
  CHECK(alone.min_clearance > 0.8);
  SafetySupervisor supervisor{SupervisorConfig{}};
  const EpisodeTrace t = Fly(scene, straight, &supervisor);
  CHECK(t.outcome == Outcome::kSuccess);
  CHECK(t.min_clearance > 0.0);
  CHECK(t.info.supervisor_interventions >= 1);
  CHECK(supervisor.stats().fallbacks == 0);
  CHECK(CountManeuver(t, Maneuver::kLeftTurn) + CountManeuver(t, Maneuver::kRightTurn) > 0);
  CHECK(t.min_altitude >= 0.5);
}

// A static sphere of radius 1.25 at (20, 30, 5) and a UAV of radius 0.25 at rest at x: the
// clearance is 20 - x - 1.5 exactly (binary-exact numbers throughout).
std::shared_ptr<const geometry::Scenario> StillScene(double x) {
  return Scene("[" + std::to_string(x) + ", 30, 5]", "[50, 30, 5]",
               "static_obstacles:\n  - {name: ball, shape: sphere, radius: 1.25, position: [20, 30, 5]}\n");
}

TEST_CASE("The trigger fires just below the threshold and not at it", "[supervisor]") {
  EnvConfig config;
  config.uav_radius_m = 0.25;
  SupervisorConfig sc;
  sc.trigger_ratio = 0.8125;  // threshold 1.625 m, exactly representable
  policy::Action still(3);
  still << 0.0f, 0.0f, -1.0f;  // zero velocity command: the UAV stays where it is

  UavNavEnv at(StillScene(16.875), config);  // clearance exactly 1.625
  at.Reset(0);
  REQUIRE(at.min_clearance() == 1.625);
  SafetySupervisor supervisor(sc);
  supervisor.Reset();
  CHECK(hybrid::DecideIn(at, supervisor, still).trigger == Trigger::kNone);

  UavNavEnv below(StillScene(16.876), config);  // 1 mm closer
  below.Reset(0);
  REQUIRE(below.min_clearance() < 1.625);
  supervisor.Reset();
  const SupervisorDecision d = hybrid::DecideIn(below, supervisor, still);
  CHECK(d.trigger == Trigger::kClearance);
  CHECK(d.intervention_started);
  CHECK(d.maneuver != Maneuver::kDive);  // every maneuver is safe; all keep a margin
  CHECK(d.chosen_clearance > 1.625);
}

TEST_CASE("Control is handed back only above the safety distance (hysteresis)", "[supervisor]") {
  EnvConfig config;
  config.uav_radius_m = 0.25;
  policy::Action still(3);
  still << 0.0f, 0.0f, -1.0f;
  UavNavEnv env(StillScene(17.25), config);  // clearance 1.25 m: inside the trigger band
  env.Reset(0);
  SafetySupervisor supervisor{SupervisorConfig{}};
  supervisor.Reset();
  std::vector<double> before;
  std::vector<Trigger> triggers;
  for (int k = 0; k < 30 && env.running(); ++k) {
    before.push_back(env.min_clearance());
    SupervisorDecision d;
    hybrid::SupervisedStep(env, supervisor, still, &d);
    triggers.push_back(d.trigger);
  }
  REQUIRE(triggers.front() == Trigger::kClearance);
  bool released = false, saw_hysteresis = false;
  for (size_t k = 0; k < triggers.size(); ++k) {
    INFO("step " << k << " clearance " << before[k]);
    if (before[k] < 1.6) CHECK(triggers[k] == Trigger::kClearance);
    if (before[k] >= 1.6 && before[k] <= 2.0) {
      CHECK(triggers[k] == Trigger::kHysteresis);
      saw_hysteresis = true;
    }
    if (before[k] > 2.0) {
      CHECK(triggers[k] == Trigger::kNone);  // a still UAV far enough away is left alone
      released = true;
    }
  }
  CHECK(saw_hysteresis);
  CHECK(released);
  // One takeover, counted once, with every supervised step recorded in the episode info.
  int supervised = 0;
  for (Trigger t : triggers) supervised += t != Trigger::kNone;
  CHECK(env.episode_info().supervisor_interventions == 1);
  CHECK(env.episode_info().supervised_steps == supervised);
  CHECK(supervisor.stats().interventions == 1);
  CHECK(supervisor.stats().supervised_steps == supervised);
  int per_maneuver = 0;
  for (int n : supervisor.stats().maneuver_steps) per_maneuver += n;
  CHECK(per_maneuver == supervised);
}

TEST_CASE("A NaN or Inf action is replaced by a maneuver; the state stays finite",
          "[supervisor]") {
  const auto scene = StillScene(5.0);  // far from the ball: nothing else would trigger
  UavNavEnv env(scene, EnvConfig{});
  env.Reset(0);
  SafetySupervisor supervisor{SupervisorConfig{}};
  supervisor.Reset();
  for (float bad : {NAN, INFINITY, -INFINITY}) {
    policy::Action a(3);
    a << 0.2f, bad, 0.0f;
    SupervisorDecision d;
    const policy::StepResult r = hybrid::SupervisedStep(env, supervisor, a, &d);
    CHECK(d.trigger == Trigger::kNonFiniteAction);
    CHECK(r.observation.allFinite());
    CHECK(env.position().allFinite());
    CHECK(std::isfinite(r.reward));
  }
  CHECK(supervisor.stats().trigger_steps[static_cast<int>(Trigger::kNonFiniteAction)] == 3);
  CHECK(env.episode_info().supervisor_interventions == 1);  // three steps, one takeover
}

TEST_CASE("The maneuvers fly the env's emergency limits, their one owner", "[supervisor]") {
  policy::Action still(3);
  still << 0.0f, 0.0f, -1.0f;  // the policy asks for nothing: any motion is the maneuver's
  for (const double speed : {2.5, 3.0}) {
    for (const double accel : {8.0, 12.0}) {
      INFO("emergency_speed " << speed << ", emergency_accel " << accel);
      EnvConfig config;
      config.emergency_speed_mps = speed;
      config.emergency_accel_mps2 = accel;
      UavNavEnv env(StillScene(17.0), config);  // clearance 3 − 1.25 − 0.3 = 1.45 m < 1.6 m
      env.Reset(0);
      SafetySupervisor supervisor{SupervisorConfig{}};
      supervisor.Reset();
      SupervisorDecision d;
      hybrid::SupervisedStep(env, supervisor, still, &d);
      REQUIRE(d.supervising());
      CHECK(d.velocity_command.norm() == Approx(speed));
      // From rest, one 0.1 s step: each axis reaches the command, at most accel · dt.
      const Eigen::Vector3d reached = d.velocity_command.cwiseMax(-0.1 * accel).cwiseMin(0.1 * accel);
      CHECK((env.velocity() - reached).cwiseAbs().maxCoeff() <= 1e-12);
    }
  }
}

TEST_CASE("A predicted violation triggers before the clearance drops below it",
          "[supervisor]") {
  // The UAV, at full speed toward a static ball, is above the trigger now but would not be
  // after the next step: the prediction catches it one step early.
  const auto scene = StillScene(5.0);
  StraightController straight;
  SafetySupervisor supervisor{SupervisorConfig{}};
  const EpisodeTrace t = Fly(scene, straight, &supervisor);
  REQUIRE(!t.decisions.empty());
  size_t first = 0;
  while (first < t.decisions.size() && !t.decisions[first].supervising()) ++first;
  REQUIRE(first < t.decisions.size());
  CHECK(t.decisions[first].trigger == Trigger::kPredicted);
  CHECK(t.clearance_before[first] >= 1.6);
  CHECK(t.min_clearance > 0.0);
}

TEST_CASE("Supervisor config files are validated with keyed errors", "[supervisor][config]") {
  const SupervisorConfig c = LoadSupervisorConfig(UAVNAV_SOURCE_DIR "/configs/supervisor.yaml");
  CHECK(c.trigger_ratio == 0.8);
  CHECK(c.horizon_s == 1.0);
  CHECK(c.prediction == PredictionMode::kConstantVelocity);
  // The shipped file holds the built-in defaults (eval uses those without --supervisor-config).
  const SupervisorConfig d;
  CHECK(c.prediction_range_m == d.prediction_range_m);
  CHECK(c.retreat_blend == d.retreat_blend);
  CHECK(c.trigger_ratio == d.trigger_ratio);
  CHECK(c.horizon_s == d.horizon_s);
  REQUIRE_THROWS_WITH(SupervisorConfigFromYaml("trigger_ratio: 1.5\n", "s.yaml"),
                      "s.yaml: trigger_ratio: must be in (0, 1], got 1.5");
  REQUIRE_THROWS_WITH(SupervisorConfigFromYaml("horizon: 1\n", "s.yaml"),
                      Catch::StartsWith("s.yaml: horizon: unknown key"));
  REQUIRE_THROWS_WITH(SupervisorConfigFromYaml("horizon_s: soon\n", "s.yaml"),
                      "s.yaml: horizon_s: expected a number, got 'soon'");
  REQUIRE_THROWS_WITH(SupervisorConfigFromYaml("prediction: psychic\n", "s.yaml"),
                      "s.yaml: prediction: must be constant_velocity or oracle, got 'psychic'");
  REQUIRE_THROWS_WITH(SupervisorConfigFromYaml("prediction_range: .nan\n", "s.yaml"),
                      "s.yaml: prediction_range: must be finite, got .nan");
  // The maneuvers' limits moved to the env config: a supervisor file naming them says where.
  REQUIRE_THROWS_WITH(SupervisorConfigFromYaml("emergency_speed: 2.5\n", "s.yaml"),
                      "s.yaml: emergency_speed: is set in the env config now (its emergency_speed "
                      "and emergency_accel are the limits the maneuvers fly); remove it from the "
                      "supervisor file");
  REQUIRE_THROWS_WITH(SupervisorConfigFromYaml("emergency_accel: 8\n", "s.yaml"),
                      Catch::StartsWith("s.yaml: emergency_accel: is set in the env config now"));
  REQUIRE_THROWS_WITH(LoadSupervisorConfig("/nonexistent.yaml"),
                      Catch::StartsWith("/nonexistent.yaml: cannot read file"));
}

}  // namespace
}  // namespace uavnav::hybrid
