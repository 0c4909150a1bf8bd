// The `egocentric` observation of UavNavEnv (DESIGN §9): values in constructed scenes worked
// out by hand in the comments, the action read in the goal-aligned frame, invariance under a
// translation of the whole scene and bounds and under a turn of the scene about z, the
// world-frame variant, and the checkpoint round trip.
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

using Eigen::Vector3d;
using geometry::Scenario;

constexpr double kPi = 3.14159265358979323846;
constexpr int kRays0 = 25;  // first ray entry

std::string V(const Vector3d& v) {
  return "[" + std::to_string(v.x()) + ", " + std::to_string(v.y()) + ", " + std::to_string(v.z()) +
         "]";
}

// A scene of the given bounds, start and goal, with a static sphere and (optionally) a moving
// sphere bobbing vertically, everything placed relative to `offset`.
std::shared_ptr<const Scenario> Scene(const Vector3d& offset, const Vector3d& size,
                                      const Vector3d& start, const Vector3d& goal,
                                      const Vector3d& ball, bool moving) {
  std::string text = "name: ego\nbounds: {min: " + V(offset) + ", max: " + V(offset + size) +
                     "}\nmin_altitude: " + std::to_string(offset.z() + 0.5) +
                     "\nstart: " + V(offset + start) + "\ngoal: " + V(offset + goal) +
                     "\nstatic_obstacles:\n  - {name: ball, shape: sphere, radius: 1, position: " +
                     V(offset + ball) + "}\n";
  text += moving ? "dynamic_obstacles:\n  - {name: bob, shape: sphere, radius: 1, trajectory: "
                   "{type: vertical, center: " +
                       V(offset + Vector3d(20, 30, 12)) + ", amplitude: 2, angular_speed: 0.5}}\n"
                 : "dynamic_obstacles: []\n";
  return std::make_shared<const Scenario>(Scenario::FromYaml(text, "ego"));
}

EnvConfig Ego(ObservationType type = ObservationType::kEgocentric) {
  EnvConfig config;
  config.observation = type;
  config.action_repeat = 5;
  config.min_vertical_speed_mps = -0.75;
  config.max_vertical_speed_mps = 0.75;
  return config;
}

policy::Action A(float x, float y, float z) {
  policy::Action a(3);
  a << x, y, z;
  return a;
}

TEST_CASE("egocentric: 59 dims, worked out by hand at the start", "[env][obs][egocentric]") {
  // 100 x 100 x 40 m, start (10, 10, 5), goal (40, 50, 15): to the goal (30, 40, 10), d = √2600;
  // the frame's +x is the heading (0.6, 0.8); the ball is far away.
  const auto scene =
      Scene(Vector3d::Zero(), {100, 100, 40}, {10, 10, 5}, {40, 50, 15}, {80, 20, 20}, false);
  UavNavEnv env(scene, Ego());
  const policy::Observation o = env.Reset(3);
  REQUIRE(env.observation_dim() == 59);
  REQUIRE(o.size() == 59);
  CHECK(env.frame_yaw() == Approx(std::atan2(40.0, 30.0)));
  const double d = std::sqrt(2600.0);
  for (int i = 0; i < 3; ++i) CHECK(o[i] == 0.0f);  // at rest
  CHECK(o[3] == Approx(50.0 / d).margin(1e-6));     // horizontal distance 50 along +x of F
  CHECK(o[4] == Approx(0.0).margin(1e-6));
  CHECK(o[5] == Approx(10.0 / d).margin(1e-6));
  CHECK(o[6] == Approx(d / (d + 10.0)).margin(1e-6));
  for (int k = 0; k < 3; ++k) {  // no moving obstacle: "beyond range", no relative velocity
    for (int i = 0; i < 3; ++i) {
      CHECK(o[7 + 3 * k + i] == 1.0f);
      CHECK(o[16 + 3 * k + i] == 0.0f);
    }
  }
  // Ray 0 (F's +x, world (0.6, 0.8)) reaches the wall y = 100 after 112.5 m: free (1). Ray 8
  // (F's −x, world (−0.6, −0.8)) meets y = 0 after 10 / 0.8 = 12.5 m (x = 0 after 16.7): 12.5 / 15.
  // Down: the floor at min_altitude 0.5 is 4.5 m below: 0.3. Up: 35 m: free.
  CHECK(o[kRays0 + 0] == 1.0f);
  CHECK(o[kRays0 + 8] == Approx(12.5 / 15.0).margin(1e-6));
  CHECK(o[kRays0 + 33] == Approx(4.5 / 15.0).margin(1e-6));
  CHECK(o[kRays0 + 32] == 1.0f);
}

TEST_CASE("egocentric: the action is read in the goal-aligned frame", "[env][obs][egocentric]") {
  const auto scene =
      Scene(Vector3d::Zero(), {100, 100, 40}, {10, 10, 5}, {40, 50, 15}, {80, 20, 20}, false);
  UavNavEnv env(scene, Ego());
  env.Reset(3);
  // a = (1, 0, 0): 1.5 m/s along F's +x = world (0.9, 1.2, 0). Per axis 4 m/s² over 5 × 0.1 s:
  // vx 0.4, 0.8, 0.9 and vy 0.4, 0.8, 1.2: both reached within the decision.
  const policy::StepResult r = env.Step(A(1, 0, 0));
  CHECK(env.velocity().x() == Approx(0.9).margin(1e-9));
  CHECK(env.velocity().y() == Approx(1.2).margin(1e-9));
  CHECK(env.velocity().z() == Approx(0.0).margin(1e-9));
  // The observation's frame is turned anew toward the goal from the new position (the per-axis
  // acceleration limit bent the path a little off the heading): v in that frame, / 1.5.
  const Vector3d to_goal = Vector3d(40, 50, 15) - env.position();
  const double yaw = std::atan2(to_goal.y(), to_goal.x());
  CHECK(env.frame_yaw() == Approx(yaw));
  const Vector3d v = env.velocity();
  CHECK(r.observation[0] ==
        Approx((std::cos(yaw) * v.x() + std::sin(yaw) * v.y()) / 1.5).margin(1e-6));
  CHECK(r.observation[1] ==
        Approx((-std::sin(yaw) * v.x() + std::cos(yaw) * v.y()) / 1.5).margin(1e-6));
  CHECK(r.observation[0] > 0.99f);
  // The supervisor's and the baselines' conversions agree with the env's.
  const Vector3d command = env.ActionToVelocityCommand(Eigen::Vector3f(0.5f, -0.25f, 0.5f));
  const Eigen::Vector3f back = env.VelocityCommandToAction(command);
  CHECK(back.x() == Approx(0.5).margin(1e-6));
  CHECK(back.y() == Approx(-0.25).margin(1e-6));
  CHECK(back.z() == Approx(0.5).margin(1e-6));
}

TEST_CASE("egocentric: a translated scene and bounds read the same", "[env][obs][egocentric]") {
  const Vector3d size(70, 60, 30), start(10, 12, 6), goal(55, 40, 14), ball(30, 26, 9);
  UavNavEnv a(Scene(Vector3d::Zero(), size, start, goal, ball, true), Ego());
  UavNavEnv b(Scene(Vector3d(137.5, -41.25, 3.0), size, start, goal, ball, true), Ego());
  policy::Observation oa = a.Reset(9), ob = b.Reset(9);
  const policy::Action actions[] = {A(1, 0.2f, 0.3f), A(0.4f, -1, 0), A(1, 1, -0.5f)};
  for (int step = 0; step < 24 && a.running(); ++step) {
    INFO("step " << step);
    REQUIRE(b.running());
    for (int i = 0; i < oa.size(); ++i) CHECK(oa[i] == Approx(ob[i]).margin(1e-5));
    oa = a.Step(actions[step % 3]).observation;
    ob = b.Step(actions[step % 3]).observation;
  }
}

TEST_CASE("egocentric: a scene turned about z reads the same, egocentric_world does not",
          "[env][obs][egocentric]") {
  // A square area turned by 90° about its centre (50, 50): (x, y) -> (100 − y, x).
  const auto turn = [](const Vector3d& p) { return Vector3d(100 - p.y(), p.x(), p.z()); };
  const Vector3d size(100, 100, 30), start(12, 20, 6), goal(70, 64, 12), ball(40, 43, 8);
  const auto plain = Scene(Vector3d::Zero(), size, start, goal, ball, false);
  const auto turned = Scene(Vector3d::Zero(), size, turn(start), turn(goal), turn(ball), false);
  UavNavEnv a(plain, Ego()), b(turned, Ego());
  policy::Observation oa = a.Reset(1), ob = b.Reset(1);
  CHECK(b.frame_yaw() == Approx(a.frame_yaw() + kPi / 2));
  for (int step = 0; step < 15; ++step) {
    INFO("step " << step);
    for (int i = 0; i < oa.size(); ++i) CHECK(oa[i] == Approx(ob[i]).margin(1e-5));
    oa = a.Step(A(1, 0.3f, 0.2f)).observation;
    ob = b.Step(A(1, 0.3f, 0.2f)).observation;
  }
  // Both UAVs flew the same path, turned.
  CHECK((turn(a.position()) - b.position()).norm() < 1e-9);
  // In the world frame the goal direction turns with the scene.
  UavNavEnv wa(plain, Ego(ObservationType::kEgocentricWorld));
  UavNavEnv wb(turned, Ego(ObservationType::kEgocentricWorld));
  const policy::Observation pa = wa.Reset(1), pb = wb.Reset(1);
  CHECK(wa.frame_yaw() == 0.0);
  CHECK(pb[3] == Approx(-pa[4]).margin(1e-6));
  CHECK(pb[4] == Approx(pa[3]).margin(1e-6));
}

TEST_CASE("egocentric: checkpoints record it and the rays' scale", "[env][obs][egocentric]") {
  EnvConfig trained = Ego();
  trained.ray_range_m = 12.0;
  const policy::Metadata metadata = EnvMetadata(trained, "missions_train");
  CHECK(metadata.at("env.observation") == "egocentric");
  CHECK(metadata.at("env.ray_range") == "12");
  const EnvConfig applied = ApplyEnvMetadata(EnvConfig{}, metadata);
  CHECK(applied.observation == ObservationType::kEgocentric);
  CHECK(applied.ray_range_m == 12.0);
  CHECK(applied.min_vertical_speed_mps == -0.75);
  CHECK(ParseObservationType("egocentric_world") == ObservationType::kEgocentricWorld);
  CHECK(ToString(ObservationType::kEgocentricWorld) == "egocentric_world");
}

}  // namespace
}  // namespace uavnav::hybrid
