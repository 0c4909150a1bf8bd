// Tests of hybrid::UavNavEnv against hand-derived numbers (DESIGN §3, paper Eq. (8)–(12)).
// Every expected value below is worked out in the comment next to it, not read back from the
// implementation.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/kinematics.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using geometry::Scenario;

std::string Vec(const Vector3d& p) {
  std::ostringstream out;
  out.precision(17);
  out << "[" << p.x() << ", " << p.y() << ", " << p.z() << "]";
  return out.str();
}

std::string Sphere(const std::string& name, double radius, const Vector3d& position) {
  std::ostringstream out;
  out.precision(17);
  out << "  - {name: " << name << ", shape: sphere, radius: " << radius
      << ", position: " << Vec(position) << "}\n";
  return out.str();
}

// A scene in the default 60 x 60 x 30 m bounds with the given static spheres (YAML lines).
std::shared_ptr<const Scenario> Scene(const Vector3d& start, const Vector3d& goal,
                                      const std::string& static_obstacles,
                                      const std::string& rest = "") {
  std::string text = "name: test\nbounds: {min: [0, 0, 0], max: [60, 60, 30]}\nmin_altitude: 0.5\n";
  text += "start: " + Vec(start) + "\ngoal: " + Vec(goal) + "\n";
  if (!static_obstacles.empty()) text += "static_obstacles:\n" + static_obstacles;
  text += rest;
  return std::make_shared<const Scenario>(Scenario::FromYaml(text, "test"));
}

// A far obstacle (≥ 20 m from everything the tests use), so that R3 = 0.
const std::string kFarSphere = Sphere("far", 1.0, Vector3d(55, 55, 25));

policy::Action A(float x, float y, float z) {
  policy::Action a(3);
  a << x, y, z;
  return a;
}
// vx = vy = 0, vz = 0.75 (−1 + 1) = 0: the UAV holds still.
const policy::Action kStill = A(0, 0, -1);

EnvConfig Config(Profile profile = Profile::kHybrid) {
  EnvConfig config;
  config.profile = profile;
  return config;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Kinematics

TEST_CASE("action mapping: vx, vy = 1.5 a, vz = 0.75 (a_z + 1), clipped", "[env][kinematics]") {
  const EnvConfig config;
  CHECK(ActionToVelocity(config, Vector3f(1, -1, -1)).isApprox(Vector3d(1.5, -1.5, 0.0)));
  CHECK(ActionToVelocity(config, Vector3f(0, 0, 0)).isApprox(Vector3d(0, 0, 0.75)));
  CHECK(ActionToVelocity(config, Vector3f(0.5f, -0.5f, 1)).isApprox(Vector3d(0.75, -0.75, 1.5)));
  CHECK(ActionToVelocity(config, Vector3f(3, -7, 9)).isApprox(Vector3d(1.5, -1.5, 1.5)));
  CHECK(ActionToVelocity(config, Vector3f(0, 0, -5)).isApprox(Vector3d(0, 0, 0)));
  // Inverse on the command box: 0.75 / 1.5 = 0.5, vz 0.375 → 0.375 / 0.75 − 1 = −0.5.
  CHECK(VelocityToAction(config, Vector3d(0.75, -1.5, 0.375)).isApprox(Vector3f(0.5f, -1, -0.5f)));
  // Outside the box: clamped (descent is not available to the policy).
  CHECK(VelocityToAction(config, Vector3d(4, -4, -1)).isApprox(Vector3f(1, -1, -1)));
}

TEST_CASE("constant command reaches v_cmd after |dv| / a_max and positions integrate exactly",
          "[env][kinematics]") {
  const EnvConfig config;
  const KinematicLimits limits = KinematicLimits::Policy(config);
  FlightVolume volume{Vector3d(0, 0, 0.5), Vector3d(60, 60, 30)};
  UavState s;
  s.position = Vector3d(10, 20, 5);
  // |dv| = 1.2 m/s at 4 m/s² → 0.3 s = 3 steps; each step adds 0.4 m/s.
  const Vector3d command(1.2, -1.2, 1.2);
  const double expected_v[] = {0.4, 0.8, 1.2, 1.2, 1.2};
  double x = 10, y = 20, z = 5;
  for (int k = 0; k < 5; ++k) {
    s = PredictKinematics(s, command, limits, volume, 0.1);
    x += expected_v[k] * 0.1;
    y -= expected_v[k] * 0.1;
    z += expected_v[k] * 0.1;
    CHECK(s.velocity.x() == Approx(expected_v[k]).margin(1e-12));
    CHECK(s.velocity.y() == Approx(-expected_v[k]).margin(1e-12));
    CHECK(s.velocity.z() == Approx(expected_v[k]).margin(1e-12));
  }
  // p(0.5 s) = p0 + 0.1 (0.4 + 0.8 + 1.2 + 1.2 + 1.2) = p0 + 0.48.
  CHECK(s.position.x() == Approx(10.48).margin(1e-12));
  CHECK(s.position.y() == Approx(19.52).margin(1e-12));
  CHECK(s.position.z() == Approx(5.48).margin(1e-12));

  // Reversal 1.2 → −1.2 in x: |dv| = 2.4 → 0.6 s = 6 steps, linear in between.
  for (int k = 1; k <= 6; ++k) {
    s = PredictKinematics(s, Vector3d(-1.2, -1.2, 1.2), limits, volume, 0.1);
    CHECK(s.velocity.x() == Approx(1.2 - 0.4 * k).margin(1e-12));
  }
  // The command is clamped to the policy box: vz ≥ 0 and |vx| ≤ 1.5.
  s = PredictKinematics(UavState{Vector3d(10, 10, 5), Vector3d(1.5, 0, 0)}, Vector3d(9, 0, -1),
                        limits, volume, 0.1);
  CHECK(s.velocity.x() == Approx(1.5));
  CHECK(s.velocity.z() == Approx(0.0).margin(1e-15));
}

TEST_CASE("env Step follows the closed-form response of the mapped command", "[env][kinematics]") {
  UavNavEnv env(Scene(Vector3d(10, 10, 5), Vector3d(50, 50, 10), kFarSphere), Config());
  env.Reset(1);
  // a = (1, −1, 1) → v_cmd = (1.5, −1.5, 1.5); |dv| / a_max = 0.375 s → steps 1..3 at
  // 0.4, 0.8, 1.2 m/s, then 1.5 m/s from step 4 (the first step at t ≥ 0.375 s).
  const double expected_v[] = {0.4, 0.8, 1.2, 1.5, 1.5, 1.5};
  double x = 10;
  for (int k = 0; k < 6; ++k) {
    env.Step(A(1, -1, 1));
    x += 0.1 * expected_v[k];
    CHECK(env.velocity().x() == Approx(expected_v[k]).margin(1e-12));
    CHECK(env.velocity().y() == Approx(-expected_v[k]).margin(1e-12));
    CHECK(env.velocity().z() == Approx(expected_v[k]).margin(1e-12));
  }
  // x(0.6 s) = 10 + 0.1 (0.4 + 0.8 + 1.2 + 3·1.5) = 10.69.
  CHECK(x == Approx(10.69));
  CHECK(env.position().x() == Approx(10.69).margin(1e-12));
  CHECK(env.position().y() == Approx(10 - 0.69).margin(1e-12));
  CHECK(env.position().z() == Approx(5.69).margin(1e-12));
  CHECK(env.time() == Approx(0.6));
}

TEST_CASE("the floor and the bounds clamp the position and zero the outward velocity",
          "[env][kinematics]") {
  SECTION("altitude floor, with an emergency descent") {
    UavNavEnv env(Scene(Vector3d(10, 10, 0.6), Vector3d(50, 50, 10), kFarSphere), Config());
    env.Reset(1);
    const KinematicLimits emergency = env.emergency_limits();
    // Step 1: vz = −0.8 (8 m/s² · 0.1 s) → z = 0.6 − 0.08 = 0.52, above the floor.
    env.StepVelocityCommand(Vector3d(1, 0, -2.5), emergency);
    CHECK(env.position().z() == Approx(0.52));
    CHECK(env.velocity().z() == Approx(-0.8));
    // Step 2: vz = −1.6 → z = 0.36 < 0.5: clamped to 0.5, vz zeroed; vx keeps integrating.
    env.StepVelocityCommand(Vector3d(1, 0, -2.5), emergency);
    CHECK(env.position().z() == 0.5);
    CHECK(env.velocity().z() == 0.0);
    CHECK(env.velocity().x() == Approx(1.0));    // 0.8, then 1.0 (commanded)
    CHECK(env.position().x() == Approx(10.18));  // 10 + 0.08 + 0.1
    // Climbing again is not blocked: the inward component survives.
    env.StepVelocityCommand(Vector3d(0, 0, 1), emergency);
    CHECK(env.velocity().z() == Approx(0.8));
    CHECK(env.position().z() == Approx(0.58));
  }
  SECTION("upper x bound") {
    UavNavEnv env(Scene(Vector3d(59.9, 30, 10), Vector3d(30, 50, 10), kFarSphere), Config());
    env.Reset(1);
    // vx = 0.4 → 59.94; 0.8 → 60.02 > 60: clamped, vx zeroed, vy unaffected.
    env.Step(A(1, 1, -1));
    CHECK(env.position().x() == Approx(59.94));
    env.Step(A(1, 1, -1));
    CHECK(env.position().x() == 60.0);
    CHECK(env.velocity().x() == 0.0);
    CHECK(env.velocity().y() == Approx(0.8));
    CHECK(env.position().y() == Approx(30.12));
  }
  SECTION("lower y bound") {
    UavNavEnv env(Scene(Vector3d(30, 0.05, 10), Vector3d(30, 50, 10), kFarSphere), Config());
    env.Reset(1);
    env.Step(A(0, -1, -1));  // vy = −0.4 → y = 0.01
    CHECK(env.position().y() == Approx(0.01));
    env.Step(A(0, -1, -1));  // vy = −0.8 → y = −0.07: clamped to 0
    CHECK(env.position().y() == 0.0);
    CHECK(env.velocity().y() == 0.0);
  }
}

// ---------------------------------------------------------------------------------------------
// Rewards, each term alone

TEST_CASE("R1 = d_prev - d: sign and size", "[env][reward]") {
  // Goal 40 m straight along +x; nothing within the caution distance.
  UavNavEnv env(Scene(Vector3d(10, 10, 5), Vector3d(50, 10, 5), kFarSphere), Config());
  env.Reset(1);
  // Toward the goal at vx = 0.4, then 0.8: d falls by 0.04, then 0.08.
  CHECK(env.Step(A(1, 0, -1)).reward == Approx(0.04));
  CHECK(env.last_reward_terms().progress == Approx(0.04));
  CHECK(env.Step(A(1, 0, -1)).reward == Approx(0.08));
  // Braking: 0.8 → 0.4 → the UAV still approaches by 0.04.
  CHECK(env.Step(A(0, 0, -1)).reward == Approx(0.04));
  // Away from the goal: 0.4 → 0, then −0.4: R1 = 0, then −0.04.
  CHECK(env.Step(A(-1, 0, -1)).reward == Approx(0.0).margin(1e-12));
  CHECK(env.Step(A(-1, 0, -1)).reward == Approx(-0.04));
  CHECK(env.last_reward_terms().goal == 0.0);
  CHECK(env.last_reward_terms().obstacle == 0.0);
  CHECK(env.last_reward_terms().hover == 0.0);
  // Episode statistics: path 0.04 + 0.08 + 0.04 + 0 + 0.04, return 0.04 + 0.08 + 0.04 − 0.04.
  CHECK(env.episode_info().path_length_m == Approx(0.20));
  CHECK(env.episode_info().episode_return == Approx(0.12));
  CHECK(env.episode_info().time_s == Approx(0.5));
  CHECK(env.episode_info().steps == 5);
}

TEST_CASE("R2 = 10 max(0, 3 - d) + 20 max(0, 2 - d), continuous at 2 and 3", "[env][reward]") {
  const Vector3d goal(30, 30, 10);
  auto reward_at = [&](double d) {
    UavNavEnv env(Scene(goal - Vector3d(d, 0, 0), goal, kFarSphere), Config());
    env.Reset(1);
    const policy::StepResult r = env.Step(kStill);  // R1 = 0, R3 = 0, R4 = 0 (first step)
    CHECK(env.last_reward_terms().progress == 0.0);
    CHECK_FALSE(r.terminated);
    CHECK(r.reward == env.last_reward_terms().goal);
    return r.reward;
  };
  CHECK(reward_at(2.5) == Approx(5.0));   // 10 · 0.5
  CHECK(reward_at(2.0) == Approx(10.0));  // 10 · 1 + 0
  CHECK(reward_at(1.5) == Approx(25.0));  // 10 · 1.5 + 20 · 0.5
  CHECK(reward_at(3.5) == Approx(0.0).margin(1e-12));
  CHECK(reward_at(2.0 - 1e-7) == Approx(10.0).margin(1e-5));
  CHECK(reward_at(2.0 + 1e-7) == Approx(10.0).margin(1e-5));
  CHECK(reward_at(3.0 - 1e-7) == Approx(0.0).margin(1e-5));
  CHECK(reward_at(3.0 + 1e-7) == Approx(0.0).margin(1e-5));
}

TEST_CASE("goal_reward difference pays R2's bands as Phi(d) - Phi(d_prev)", "[env][reward]") {
  // Phi(d) = 10 max(0, 3 - d) + 20 max(0, 2 - d), written out here independently.
  auto phi = [](double d) { return 10 * std::max(0.0, 3 - d) + 20 * std::max(0.0, 2 - d); };
  const Vector3d goal(30, 30, 10);
  EnvConfig config = Config();
  config.goal_reward = GoalReward::kDifference;
  UavNavEnv env(Scene(goal - Vector3d(3.5, 0, 0), goal, kFarSphere), config);
  env.Reset(1);
  // Fly +x toward the goal: the band terms telescope to Phi(d_now) - Phi(3.5) = Phi(d_now).
  double sum = 0;
  double d = 3.5;
  for (int k = 0; k < 12; ++k) {
    env.Step(A(1, 0, -1));
    sum += env.last_reward_terms().goal;
    d = env.goal_distance();
    CHECK(sum == Approx(phi(d)).margin(1e-9));
  }
  REQUIRE(d < 2.0);  // inside both bands: Phi(1.x) is well above 0
  // Holding still in the bands (even with the hover penalty) pays no band reward at all,
  // where per_step would pay Phi(d) every step.
  for (int k = 0; k < 5; ++k) {
    const double before = env.goal_distance();
    env.Step(kStill);
    CHECK(env.last_reward_terms().goal == Approx(phi(env.goal_distance()) - phi(before)).margin(1e-9));
  }
  const double still_d = env.goal_distance();
  env.Step(kStill);
  CHECK(env.goal_distance() == Approx(still_d).margin(1e-12));
  CHECK(env.last_reward_terms().goal == Approx(0.0).margin(1e-9));
  CHECK(ToString(GoalReward::kDifference) == "difference");
  CHECK(ParseGoalReward("per_step") == GoalReward::kPerStep);
  CHECK_THROWS_WITH(ParseGoalReward("once"), Catch::Contains("per_step or difference, got 'once'"));
}

TEST_CASE("success at d < 1: +200 and terminated", "[env][reward]") {
  const Vector3d goal(30, 30, 10);
  SECTION("starting at d = 0.9") {
    UavNavEnv env(Scene(goal - Vector3d(0.9, 0, 0), goal, kFarSphere), Config());
    env.Reset(1);
    const policy::StepResult r = env.Step(kStill);
    // 10 · 2.1 + 20 · 1.1 + 200 = 243.
    CHECK(r.reward == Approx(243.0));
    CHECK(r.terminated);
    CHECK_FALSE(r.truncated);
    CHECK(env.episode_info().outcome == Outcome::kSuccess);
  }
  SECTION("flying in from d = 1.05") {
    UavNavEnv env(Scene(goal - Vector3d(1.05, 0, 0), goal, kFarSphere), Config());
    env.Reset(1);
    // Step 1: d = 1.01, R1 = 0.04, R2 = 10 · 1.99 + 20 · 0.99 = 39.7: not yet.
    policy::StepResult r = env.Step(A(1, 0, -1));
    CHECK(r.reward == Approx(0.04 + 39.7));
    CHECK_FALSE(r.terminated);
    // Step 2: d = 0.93, R1 = 0.08, R2 = 10 · 2.07 + 20 · 1.07 + 200 = 242.1.
    r = env.Step(A(1, 0, -1));
    CHECK(r.reward == Approx(0.08 + 242.1));
    CHECK(r.terminated);
    CHECK(env.episode_info().outcome == Outcome::kSuccess);
    CHECK(env.goal_distance() == Approx(0.93));
  }
}

TEST_CASE("R3 = -2/c in the caution band", "[env][reward]") {
  // Sphere radius 1 at (30, 30, 10), UAV radius 0.3: c = centre distance − 1.3.
  const Vector3d center(30, 30, 10);
  auto reward_at_clearance = [&](double c, Profile profile) {
    UavNavEnv env(
        Scene(center - Vector3d(c + 1.3, 0, 0), Vector3d(50, 50, 10), Sphere("ball", 1.0, center)),
        Config(profile));
    env.Reset(1);
    CHECK(env.min_clearance() == Approx(c).margin(1e-9));
    const policy::StepResult r = env.Step(kStill);
    CHECK_FALSE(r.terminated);
    CHECK(r.reward == env.last_reward_terms().obstacle);
    CHECK_FALSE(env.episode_info().safety_violated);
    return r.reward;
  };
  for (Profile profile : {Profile::kPaper, Profile::kHybrid}) {
    CHECK(reward_at_clearance(2.5, profile) == Approx(-0.8));
    CHECK(reward_at_clearance(2.05, profile) == Approx(-2.0 / 2.05));
    CHECK(reward_at_clearance(3.4, profile) == Approx(-2.0 / 3.4));
    CHECK(reward_at_clearance(3.6, profile) == 0.0);
  }
}

TEST_CASE("below the safety distance and at contact, per profile", "[env][reward]") {
  const Vector3d center(30, 30, 10);
  auto env_at = [&](double c, Profile profile) {
    auto env = std::make_unique<UavNavEnv>(
        Scene(center - Vector3d(c + 1.3, 0, 0), Vector3d(50, 50, 10), Sphere("ball", 1.0, center)),
        Config(profile));
    env->Reset(1);
    return env;
  };
  SECTION("paper: c = 1.5 is a collision with -20") {
    auto env = env_at(1.5, Profile::kPaper);
    const policy::StepResult r = env->Step(kStill);
    CHECK(r.reward == Approx(-20.0));
    CHECK(r.terminated);
    CHECK_FALSE(r.truncated);
    CHECK(env->episode_info().outcome == Outcome::kCollision);
    CHECK(env->episode_info().safety_violated);
  }
  SECTION("paper: contact c = -0.1 is also -20") {
    auto env = env_at(-0.1, Profile::kPaper);
    const policy::StepResult r = env->Step(kStill);
    CHECK(r.reward == Approx(-20.0));
    CHECK(r.terminated);
    CHECK(env->episode_info().outcome == Outcome::kCollision);
  }
  SECTION("hybrid: c = 1.5 is -20 per step and a violation, not an end") {
    auto env = env_at(1.5, Profile::kHybrid);
    for (int k = 0; k < 3; ++k) {
      const policy::StepResult r = env->Step(kStill);
      CHECK(r.reward == Approx(-20.0));
      CHECK_FALSE(r.terminated);
    }
    CHECK(env->episode_info().outcome == Outcome::kRunning);
    CHECK(env->episode_info().safety_violated);
    CHECK(env->episode_info().safety_violation_steps == 3);
    CHECK(env->episode_info().min_clearance_m == Approx(1.5).margin(1e-9));
  }
  SECTION("hybrid: contact c = -0.1 gives contact_penalty and a collision") {
    auto env = env_at(-0.1, Profile::kHybrid);
    CHECK(env->min_clearance() == Approx(-0.1).margin(1e-9));  // analytic depth
    const policy::StepResult r = env->Step(kStill);
    CHECK(r.reward == Approx(-200.0));
    CHECK(r.terminated);
    CHECK(env->episode_info().outcome == Outcome::kCollision);
  }
  SECTION("hybrid: flying into contact from c = 0.05") {
    auto env = env_at(0.05, Profile::kHybrid);
    // Step 1: vx = 0.4 → c = 0.01 > 0: −20 (plus R1 toward nothing relevant).
    policy::StepResult r = env->Step(A(1, 0, -1));
    CHECK(env->min_clearance() == Approx(0.01).margin(1e-9));
    CHECK(env->last_reward_terms().obstacle == Approx(-20.0));
    CHECK_FALSE(r.terminated);
    // Step 2: vx = 0.8 → c = −0.07: contact.
    r = env->Step(A(1, 0, -1));
    CHECK(env->min_clearance() == Approx(-0.07).margin(1e-9));
    CHECK(env->last_reward_terms().obstacle == Approx(-200.0));
    CHECK(r.terminated);
    CHECK(env->episode_info().outcome == Outcome::kCollision);
  }
}

TEST_CASE("hover penalty exactly on the 20th still step, not before", "[env][reward]") {
  auto make = [] {
    return std::make_unique<UavNavEnv>(Scene(Vector3d(10, 10, 5), Vector3d(50, 50, 10), kFarSphere),
                                       Config());
  };
  SECTION("still from the start") {
    auto env = make();
    env->Reset(1);
    for (int step = 1; step <= 19; ++step) {
      const policy::StepResult r = env->Step(kStill);
      INFO("step " << step);
      CHECK(r.reward == 0.0);
    }
    // p_20 equals each of p_0 .. p_19.
    CHECK(env->Step(kStill).reward == -10.0);
    CHECK(env->last_reward_terms().hover == -10.0);
    CHECK(env->Step(kStill).reward == -10.0);
    // Moving again: p_22 is only 0.04 m from each of p_2 .. p_21 → still hovering;
    // p_23 is 0.12 m from them → not.
    env->Step(A(1, 0, -1));
    CHECK(env->last_reward_terms().hover == -10.0);
    env->Step(A(1, 0, -1));
    CHECK(env->last_reward_terms().hover == 0.0);
    // Reset empties the window: a new episode again waits 20 still steps.
    env->Reset(1);
    for (int step = 1; step <= 19; ++step) {
      env->Step(kStill);
      CHECK(env->last_reward_terms().hover == 0.0);
    }
    env->Step(kStill);
    CHECK(env->last_reward_terms().hover == -10.0);
  }
  SECTION("after moving: counted from the last position more than 0.1 m away") {
    auto env = make();
    env->Reset(1);
    // x: p1 = +0.04, p2 = +0.12 (v 0.4, 0.8); stop: p3 = +0.16 (v 0.4), then v = 0.
    // From p3, the positions within 0.1 m are p2 (0.04) and p3 onward; p1 is 0.12 away.
    // Step t is penalised iff p_{t-20} .. p_{t-1} are all within 0.1 m: t − 20 ≥ 2 → t ≥ 22.
    env->Step(A(1, 0, -1));
    env->Step(A(1, 0, -1));
    for (int step = 3; step <= 21; ++step) {
      env->Step(kStill);
      INFO("step " << step);
      CHECK(env->last_reward_terms().hover == 0.0);
    }
    CHECK(env->position().x() == Approx(10.16));
    env->Step(kStill);
    CHECK(env->last_reward_terms().hover == -10.0);
  }
  SECTION("slow drift: the largest displacement over the window decides") {
    // 0.04 m/s = 0.004 m per step: p_20 − p_0 = 0.08 < 0.1 → penalised from step 20.
    auto env = make();
    env->Reset(1);
    for (int step = 1; step <= 19; ++step) {
      env->StepVelocityCommand(Vector3d(0.04, 0, 0), env->policy_limits());
      CHECK(env->last_reward_terms().hover == 0.0);
    }
    env->StepVelocityCommand(Vector3d(0.04, 0, 0), env->policy_limits());
    CHECK(env->last_reward_terms().hover == -10.0);
    // 0.06 m/s: 20 steps span 0.12 m > 0.1 → never penalised.
    auto env2 = make();
    env2->Reset(1);
    for (int step = 1; step <= 40; ++step) {
      env2->StepVelocityCommand(Vector3d(0.06, 0, 0), env2->policy_limits());
      CHECK(env2->last_reward_terms().hover == 0.0);
    }
  }
}

// ---------------------------------------------------------------------------------------------
// Observations

TEST_CASE("paper15: normalisation, the 3 nearest sorted by clearance, clipping", "[env][obs]") {
  // UAV at (30, 30, 10). Nearest surface points (centre − r · unit direction), clearances
  // (centre distance − r − 0.3):
  //   a: (34, 30, 10) r 1 → q − p = (3, 0, 0),  c = 2.7
  //   b: (30, 24, 10) r 1 → q − p = (0, −5, 0), c = 4.7
  //   c: (30, 30, 25) r 2 → q − p = (0, 0, 13), c = 12.7 (beyond the 10 m range: clipped)
  //   d: (10, 30, 10) r 1 → c = 18.7, not among the 3 nearest
  // Listed out of order so that sorting matters.
  const std::string obstacles =
      Sphere("d", 1, Vector3d(10, 30, 10)) + Sphere("c", 2, Vector3d(30, 30, 25)) +
      Sphere("a", 1, Vector3d(34, 30, 10)) + Sphere("b", 1, Vector3d(30, 24, 10));
  UavNavEnv env(Scene(Vector3d(30, 30, 10), Vector3d(50, 50, 10), obstacles), Config());
  CHECK(env.observation_dim() == 15);
  CHECK(env.action_dim() == 3);
  const policy::Observation o = env.Reset(1);
  REQUIRE(o.size() == 15);
  const float expected[15] = {0.5f, 0.5f, 1.0f / 3, 0, 0, 0, 0.3f, 0, 0, 0, -0.5f, 0, 0, 0, 1.0f};
  for (int i = 0; i < 15; ++i) {
    INFO("component " << i);
    CHECK(o[i] == Approx(expected[i]).margin(1e-6));
  }
  REQUIRE(env.num_nearest() == 3);
  CHECK(env.nearest_clearances()[0].distance_m == Approx(2.7));
  CHECK(env.nearest_clearances()[1].distance_m == Approx(4.7));
  CHECK(env.nearest_clearances()[2].distance_m == Approx(12.7));
  CHECK(env.min_clearance() == Approx(2.7));

  // One step at a = (1, 0, −1): v = (0.4, 0, 0), p = (30.04, 30, 10).
  policy::Observation o1 = env.Step(A(1, 0, -1)).observation;
  CHECK(o1[0] == Approx(30.04 / 60).margin(1e-6));
  CHECK(o1[3] == Approx(0.4 / 1.5).margin(1e-6));
  CHECK(o1[6] == Approx(0.296).margin(1e-6));  // (33 − 30.04) / 10
  CHECK(o1 == env.CurrentObservation());

  // Velocity beyond 1.5 m/s is clipped: emergency −x at 8 m/s²: −0.8, −1.6, −2.4, −2.5.
  policy::Observation o2 =
      env.StepVelocityCommand(Vector3d(-2.5, 0, 0), env.emergency_limits()).observation;
  CHECK(o2[3] == Approx(-0.4 / 1.5).margin(1e-6));  // 0.4 − 0.8 = −0.4
  for (int k = 0; k < 3; ++k) {
    o2 = env.StepVelocityCommand(Vector3d(-2.5, 0, 0), env.emergency_limits()).observation;
  }
  CHECK(env.velocity().x() == Approx(-2.5));
  CHECK(o2[3] == -1.0f);
  for (int i = 0; i < 15; ++i) CHECK(std::abs(o2[i]) <= 1.0f);
}

TEST_CASE("extended27: goal vector and relative obstacle velocities", "[env][obs]") {
  // b moves on a circle in the yz plane: centre (30, 22, 10), radius 2, ω = 0.5 rad/s, so at
  // t = 0 it is at (30, 24, 10) with velocity r ω (0, −sin 0, cos 0) = (0, 0, 1).
  const std::string statics =
      Sphere("c", 2, Vector3d(30, 30, 25)) + Sphere("a", 1, Vector3d(34, 30, 10));
  const std::string dynamic =
      "dynamic_obstacles:\n"
      "  - name: b\n    shape: sphere\n    radius: 1\n"
      "    trajectory: {type: circular, center: [30, 22, 10], radius: 2, angular_speed: 0.5, "
      "plane: yz}\n";
  EnvConfig config;
  config.observation = ObservationType::kExtended27;
  UavNavEnv env(Scene(Vector3d(30, 30, 10), Vector3d(50, 50, 10), statics, dynamic), config);
  CHECK(env.observation_dim() == 27);
  const policy::Observation o = env.Reset(1);
  REQUIRE(o.size() == 27);
  // Nearest order a (2.7), b (4.7), c (12.7) as in the paper15 test.
  CHECK(o[6] == Approx(0.3f).margin(1e-6));
  CHECK(o[10] == Approx(-0.5f).margin(1e-6));
  // (goal − p) / 60 = (20, 20, 0) / 60.
  CHECK(o[15] == Approx(1.0 / 3).margin(1e-6));
  CHECK(o[16] == Approx(1.0 / 3).margin(1e-6));
  CHECK(o[17] == Approx(0.0).margin(1e-6));
  // Relative velocities / 1.5 with the UAV at rest: a static (0), b (0, 0, 1/1.5), c static.
  const float expected_rel[9] = {0, 0, 0, 0, 0, 1.0f / 1.5f, 0, 0, 0};
  for (int i = 0; i < 9; ++i) {
    INFO("component " << 18 + i);
    CHECK(o[18 + i] == Approx(expected_rel[i]).margin(1e-6));
  }
  // After a = (1, 0, −1): v = (0.4, 0, 0), t = 0.1, b's velocity (0, −sin 0.05, cos 0.05).
  const policy::Observation o1 = env.Step(A(1, 0, -1)).observation;
  CHECK(o1[15] == Approx((50 - 30.04) / 60).margin(1e-6));
  CHECK(o1[18] == Approx(-0.4 / 1.5).margin(1e-6));
  CHECK(o1[21] == Approx(-0.4 / 1.5).margin(1e-6));
  CHECK(o1[22] == Approx(-std::sin(0.05) / 1.5).margin(1e-6));
  CHECK(o1[23] == Approx(std::cos(0.05) / 1.5).margin(1e-6));
  CHECK(o1[24] == Approx(-0.4 / 1.5).margin(1e-6));
}

TEST_CASE("fewer than 3 obstacles: missing slots read beyond range, zero velocity", "[env][obs]") {
  EnvConfig config;
  config.observation = ObservationType::kExtended27;
  UavNavEnv env(
      Scene(Vector3d(30, 30, 10), Vector3d(50, 50, 10), Sphere("a", 1, Vector3d(34, 30, 10))),
      config);
  const policy::Observation o = env.Reset(1);
  CHECK(env.num_nearest() == 1);
  CHECK(o[6] == Approx(0.3f).margin(1e-6));
  for (int i = 9; i < 15; ++i) CHECK(o[i] == 1.0f);
  for (int i = 21; i < 27; ++i) CHECK(o[i] == 0.0f);
}

// ---------------------------------------------------------------------------------------------
// Episodes: outcomes, truncation, determinism, bad input

namespace {

// Four dynamic obstacles around the start (no statics), 3 active per episode, random phases.
std::shared_ptr<const Scenario> DynamicScene() {
  const std::string dynamic =
      "dynamic_obstacles:\n"
      "  - {name: d0, shape: sphere, radius: 1.5, trajectory: {type: circular, center: [16, 16, "
      "6], "
      "radius: 4, angular_speed: 0.4}}\n"
      "  - {name: d1, shape: box, size: [2, 2, 2], trajectory: {type: vertical, center: [20, 14, "
      "6], "
      "amplitude: 3, angular_speed: 0.6}}\n"
      "  - {name: d2, shape: cylinder, radius: 1, height: 4, trajectory: {type: line_wave, "
      "start: [12, 22, 6], end: [24, 22, 6], angular_speed: 0.3, wave_amplitude: 1}}\n"
      "  - {name: d3, shape: sphere, radius: 1, trajectory: {type: helix, center: [22, 22, 8], "
      "radius: 3, angular_speed: 0.5, vertical_amplitude: 2}}\n"
      "episode: {dynamic_count: 3, random_phase: true}\n";
  return Scene(Vector3d(10, 10, 5), Vector3d(30, 30, 8), "", dynamic);
}

policy::Action RandomAction(std::mt19937_64* rng) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  return A(u(*rng), u(*rng), u(*rng));
}

}  // namespace

TEST_CASE("every episode ends in exactly one outcome", "[env][episode]") {
  for (Profile profile : {Profile::kPaper, Profile::kHybrid}) {
    EnvConfig config = Config(profile);
    config.max_steps = 150;
    UavNavEnv env(DynamicScene(), config);
    std::mt19937_64 rng(42);
    int counts[4] = {0, 0, 0, 0};
    for (uint64_t seed = 0; seed < 30; ++seed) {
      env.Reset(seed);
      // Half the episodes fly straight at the goal (often hitting something), half randomly.
      bool done = false;
      int steps = 0;
      while (!done) {
        const Vector3d to_goal = env.goal() - env.position();
        const policy::Action a = seed % 2 == 0
                                     ? policy::Action(env.VelocityCommandToAction(to_goal))
                                     : RandomAction(&rng);
        const policy::StepResult r = env.Step(a);
        ++steps;
        REQUIRE_FALSE((r.terminated && r.truncated));
        done = r.terminated || r.truncated;
        const Outcome outcome = env.episode_info().outcome;
        if (!done) {
          REQUIRE(outcome == Outcome::kRunning);
        } else if (r.truncated) {
          REQUIRE(outcome == Outcome::kTimeout);
          REQUIRE(steps == config.max_steps);
        } else {
          REQUIRE((outcome == Outcome::kSuccess || outcome == Outcome::kCollision));
        }
      }
      REQUIRE(env.episode_info().steps == steps);
      REQUIRE_FALSE(env.running());
      REQUIRE_THROWS_WITH(env.Step(kStill), Catch::Contains("episode ended"));
      ++counts[static_cast<int>(env.episode_info().outcome)];
    }
    CHECK(counts[0] == 0);
    CHECK(counts[1] + counts[2] + counts[3] == 30);
  }
}

TEST_CASE("a timeout is truncated, never terminated", "[env][episode]") {
  EnvConfig config;
  config.max_steps = 30;
  UavNavEnv env(Scene(Vector3d(10, 10, 5), Vector3d(50, 50, 10), kFarSphere), config);
  env.Reset(3);
  for (int step = 1; step < 30; ++step) {
    const policy::StepResult r = env.Step(kStill);
    REQUIRE_FALSE(r.terminated);
    REQUIRE_FALSE(r.truncated);
  }
  const policy::StepResult r = env.Step(kStill);
  CHECK(r.truncated);
  CHECK_FALSE(r.terminated);
  CHECK(env.episode_info().outcome == Outcome::kTimeout);
  CHECK(env.episode_info().time_s == Approx(3.0));

  SECTION("success on the last allowed step is terminated, not truncated") {
    EnvConfig short_config;
    short_config.max_steps = 2;
    const Vector3d goal(30, 30, 10);
    UavNavEnv env2(Scene(goal - Vector3d(1.05, 0, 0), goal, kFarSphere), short_config);
    env2.Reset(3);
    CHECK_FALSE(env2.Step(A(1, 0, -1)).terminated);          // d = 1.01
    const policy::StepResult last = env2.Step(A(1, 0, -1));  // d = 0.93
    CHECK(last.terminated);
    CHECK_FALSE(last.truncated);
    CHECK(env2.episode_info().outcome == Outcome::kSuccess);
  }
}

TEST_CASE("determinism: same seed and actions give identical episodes", "[env][episode]") {
  const auto scene = DynamicScene();
  auto run = [&](uint64_t seed) {
    UavNavEnv env(scene, Config());
    std::vector<policy::Observation> observations{env.Reset(seed)};
    std::vector<double> rewards;
    std::mt19937_64 rng(7);
    for (int k = 0; k < 60; ++k) {
      const policy::StepResult r = env.Step(RandomAction(&rng));
      observations.push_back(r.observation);
      rewards.push_back(r.reward);
      if (r.terminated || r.truncated) break;
    }
    return std::make_pair(observations, rewards);
  };
  const auto a = run(11);
  const auto b = run(11);
  REQUIRE(a.first.size() == b.first.size());
  for (size_t k = 0; k < a.first.size(); ++k) REQUIRE(a.first[k] == b.first[k]);
  REQUIRE(a.second == b.second);

  // Another seed: another active subset or other phases, visible in the first observation
  // (all three nearest obstacles are dynamic).
  const auto c = run(12);
  CHECK_FALSE(a.first[0] == c.first[0]);

  // Reset restores the episode completely on a used env.
  UavNavEnv env(scene, Config());
  const policy::Observation first = env.Reset(11);
  for (int k = 0; k < 10; ++k) env.Step(kStill);
  CHECK(env.Reset(11) == first);
  CHECK(env.steps() == 0);
  CHECK(env.time() == 0.0);
  CHECK(env.episode_info().episode_return == 0.0);
}

TEST_CASE("different seeds draw different obstacle positions", "[env][episode]") {
  const auto scene = DynamicScene();
  UavNavEnv env(scene, Config());
  env.Reset(1);
  const std::vector<int> active1 = env.world().active();
  std::vector<Vector3d> centers1;
  for (int i = 0; i < 4; ++i) centers1.push_back(env.world().ObstaclePosition(i));
  env.Reset(2);
  bool differs = env.world().active() != active1;
  for (int i = 0; i < 4; ++i)
    differs = differs || !env.world().ObstaclePosition(i).isApprox(centers1[i]);
  CHECK(differs);
  CHECK(env.world().active().size() == 3);
}

TEST_CASE("invalid actions are rejected and leave the state untouched", "[env][errors]") {
  UavNavEnv env(Scene(Vector3d(10, 10, 5), Vector3d(50, 50, 10), kFarSphere), Config());
  REQUIRE_THROWS_WITH(env.Step(kStill), Catch::Contains("call Reset"));  // before Reset
  env.Reset(1);
  env.Step(A(1, 0.5f, 0));
  const UavState before = env.state();
  const EpisodeInfo info_before = env.episode_info();
  const double nan = std::numeric_limits<float>::quiet_NaN();
  const double inf = std::numeric_limits<float>::infinity();
  std::vector<policy::Action> bad = {A(nan, 0, 0), A(0, inf, 0), A(0, 0, -inf),
                                     policy::Action::Zero(2), policy::Action::Zero(4)};
  for (const policy::Action& a : bad) {
    CHECK_THROWS_AS(env.Step(a), std::invalid_argument);
  }
  CHECK_THROWS_WITH(env.Step(A(nan, 0, 0)), Catch::Contains("non-finite"));
  CHECK_THROWS_WITH(env.Step(policy::Action::Zero(2)), Catch::Contains("3 entries"));
  CHECK_THROWS_AS(env.StepVelocityCommand(Vector3d(nan, 0, 0), env.emergency_limits()),
                  std::invalid_argument);
  KinematicLimits broken = env.emergency_limits();
  broken.max_accel_mps2 = 0;
  CHECK_THROWS_AS(env.StepVelocityCommand(Vector3d(1, 0, 0), broken), std::invalid_argument);
  broken = env.emergency_limits();
  broken.velocity.min_vertical_speed_mps = 0.5;  // a_z = -1 would push the UAV up
  CHECK_THROWS_AS(env.StepVelocityCommand(Vector3d(1, 0, 0), broken), std::invalid_argument);
  broken = env.emergency_limits();
  broken.velocity.max_horizontal_speed_mps = nan;
  CHECK_THROWS_AS(env.StepVelocityCommand(Vector3d(1, 0, 0), broken), std::invalid_argument);

  CHECK(env.state().position == before.position);
  CHECK(env.state().velocity == before.velocity);
  CHECK(env.steps() == info_before.steps);
  CHECK(env.time() == Approx(0.1));
  CHECK(env.episode_info().episode_return == info_before.episode_return);
  CHECK(env.state().position.allFinite());
  // The env still works.
  env.Step(A(1, 0.5f, 0));
  CHECK(env.steps() == 2);
}

TEST_CASE("supervisor counters", "[env][episode]") {
  UavNavEnv env(Scene(Vector3d(10, 10, 5), Vector3d(50, 50, 10), kFarSphere), Config());
  env.Reset(1);
  env.StepVelocityCommand(Vector3d(0, 0, 2.5), env.emergency_limits());
  env.RecordSupervisedStep(true);
  env.StepVelocityCommand(Vector3d(0, 0, 2.5), env.emergency_limits());
  env.RecordSupervisedStep(false);
  env.Step(kStill);
  env.StepVelocityCommand(Vector3d(0, 0, 2.5), env.emergency_limits());
  env.RecordSupervisedStep(true);
  CHECK(env.episode_info().supervisor_interventions == 2);
  CHECK(env.episode_info().supervised_steps == 3);
  env.Reset(2);
  CHECK(env.episode_info().supervisor_interventions == 0);
  CHECK(env.episode_info().supervised_steps == 0);
}

TEST_CASE("an invalid config is refused by the constructor", "[env][errors]") {
  EnvConfig config;
  config.dt = 0;
  CHECK_THROWS_WITH(UavNavEnv(Scene(Vector3d(10, 10, 5), Vector3d(50, 50, 10), kFarSphere), config),
                    Catch::Contains("dt: must be > 0, got 0"));
  CHECK_THROWS_AS(UavNavEnv(nullptr, EnvConfig{}), std::invalid_argument);
}

}  // namespace uavnav::hybrid

namespace uavnav::hybrid {

TEST_CASE("the shipped test scenario: 5 static + 7 dynamic active, episodes run to an outcome",
          "[env][episode]") {
  auto scenario = std::make_shared<const Scenario>(
      Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR) + "/configs/scenarios/paper_test.yaml"));
  UavNavEnv env(scenario, EnvConfig{});
  const policy::Observation o = env.Reset(0);
  CHECK(o.size() == 15);
  CHECK(env.world().active().size() == 12);
  CHECK(env.position() == scenario->start());
  // The start keeps ≥ 4 m from every obstacle (DESIGN §2), so R3 is 0 on a still first step.
  CHECK(env.min_clearance() >= 4.0 - 0.3);
  std::mt19937_64 rng(5);
  policy::StepResult r;
  do {
    r = env.Step(RandomAction(&rng));
  } while (!r.terminated && !r.truncated);
  CHECK(env.episode_info().outcome != Outcome::kRunning);
  CHECK(env.episode_info().steps <= 500);
}

}  // namespace uavnav::hybrid
