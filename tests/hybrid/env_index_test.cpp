// Whole episodes on large maps with the spatial index against the same episodes without it
// (geometry::SetSpatialIndexDefault(false) while the second env is built): the shipped navigator
// under the safety supervisor, and a flyer that aims at obstacles (contacts, interventions), on
// a random map of thousands of obstacles; every observation float, reward, flag, supervisor
// decision and episode statistic compared bit for bit. (The index lives in geometry/; this file
// only flies the env and the supervisor through it.)
#include <catch2/catch.hpp>
#include <cstring>
#include <memory>

#include "same_bits.h"
#include "uavnav/core/random.h"
#include "uavnav/geometry/random_map.h"
#include "uavnav/hybrid/checkpoint_env.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/policy_controller.h"
#include "uavnav/hybrid/safety_supervisor.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

using testing::SameBits;

bool SameObservation(const policy::Observation& a, const policy::Observation& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0;
}

// An env built with the index default set to `on` (the default put back after).
std::unique_ptr<UavNavEnv> EnvWithIndex(bool on,
                                        const std::shared_ptr<const geometry::Scenario>& map,
                                        const EnvConfig& config) {
  const bool before = geometry::SpatialIndexDefault();
  geometry::SetSpatialIndexDefault(on);
  auto env = std::make_unique<UavNavEnv>(map, config);
  geometry::SetSpatialIndexDefault(before);
  return env;
}

struct Coverage {
  int decisions = 0;
  int supervised = 0;
  int collisions = 0;
  int close = 0;  // decisions ending within the caution distance (3.5 m) of an obstacle
};

// Flies `decisions` decisions in two envs side by side through two supervisors; `aim` chooses
// the action (the same for both).
template <class Aim>
Coverage FlyPair(const std::shared_ptr<const geometry::Scenario>& map, const EnvConfig& config,
                 int decisions, Aim&& aim) {
  auto fast = EnvWithIndex(true, map, config);
  auto slow = EnvWithIndex(false, map, config);
  REQUIRE(fast->world().indexed());
  REQUIRE_FALSE(slow->world().indexed());
  SafetySupervisor sup_fast{SupervisorConfig{}}, sup_slow{SupervisorConfig{}};
  Coverage coverage;
  uint64_t seed = 0;
  policy::Observation obs;
  const auto reset = [&] {
    obs = fast->Reset(seed);
    REQUIRE(SameObservation(obs, slow->Reset(seed)));
    sup_fast.Reset();
    sup_slow.Reset();
    ++seed;
  };
  reset();
  for (int d = 0; d < decisions; ++d) {
    const policy::Action action = aim(*fast, obs);
    SupervisorDecision x_decision, y_decision;
    const policy::StepResult x = SupervisedStep(*fast, sup_fast, action, &x_decision);
    const policy::StepResult y = SupervisedStep(*slow, sup_slow, action, &y_decision);
    INFO("decision " << d << ", seed " << seed - 1);
    REQUIRE(SameObservation(x.observation, y.observation));
    REQUIRE(SameBits(x.reward, y.reward));
    REQUIRE(x.terminated == y.terminated);
    REQUIRE(x.truncated == y.truncated);
    REQUIRE(x_decision.trigger == y_decision.trigger);
    REQUIRE(x_decision.maneuver == y_decision.maneuver);
    REQUIRE(SameBits(x_decision.chosen_clearance, y_decision.chosen_clearance));
    REQUIRE(SameBits(fast->min_clearance(), slow->min_clearance()));
    const EpisodeInfo& a = fast->episode_info();
    const EpisodeInfo& b = slow->episode_info();
    REQUIRE(a.outcome == b.outcome);
    REQUIRE(a.steps == b.steps);
    REQUIRE(SameBits(a.episode_return, b.episode_return));
    REQUIRE(SameBits(a.min_clearance_m, b.min_clearance_m));
    REQUIRE(a.supervised_steps == b.supervised_steps);
    obs = x.observation;
    ++coverage.decisions;
    coverage.supervised += x_decision.trigger != Trigger::kNone;
    coverage.close += fast->min_clearance() < 3.5;
    if (x.terminated || x.truncated) {
      coverage.collisions += a.outcome == Outcome::kCollision;
      reset();
    }
  }
  return coverage;
}

std::shared_ptr<const geometry::Scenario> Town() {
  geometry::RandomMapSpec spec;
  spec.num_static = 2500;
  spec.num_moving = 300;
  spec.side_m = 500.0;
  spec.mission_m = 200.0;
  spec.seed = 51;
  return geometry::RandomMapScenario(spec);
}

TEST_CASE("The navigator under the supervisor flies a large map alike with and without the index",
          "[env][index]") {
  PolicyController navigator(UAVNAV_SOURCE_DIR "/models/navigator_sac.ckpt");
  const EnvConfig config = ApplyEnvMetadata(
      LoadEnvConfig(UAVNAV_SOURCE_DIR "/configs/env/navigator.yaml"), navigator.metadata());
  const Coverage c = FlyPair(Town(), config, 1500, [&](UavNavEnv& env, const policy::Observation& o) {
    return ActIn(navigator, env, o);
  });
  CHECK(c.close > 200);     // 721 of the 1500 when written
  CHECK(c.supervised > 20);  // 64
}

TEST_CASE("A flyer aiming at obstacles flies a large map alike with and without the index",
          "[env][index]") {
  // Toward the goal, every other 3 s at the nearest obstacle's centre, with noise: close passes,
  // interventions and contacts.
  const EnvConfig config = LoadEnvConfig(UAVNAV_SOURCE_DIR "/configs/env/navigator.yaml");
  core::Rng rng(52);
  int decision = 0;
  const Coverage c = FlyPair(Town(), config, 2500, [&](UavNavEnv& env, const policy::Observation&) {
    Eigen::Vector3d aim = env.goal();
    if ((decision++ / 6) % 2 == 1 && env.num_nearest() > 0) {
      aim = env.world().ObstaclePosition(env.nearest_clearances()[0].obstacle);
    }
    Eigen::Vector3f a = env.VelocityCommandToAction(2.0 * (aim - env.position()).normalized());
    for (int i = 0; i < 3; ++i) a[i] += static_cast<float>(rng.Uniform(-0.3, 0.3));
    return policy::Action(a.cwiseMax(-1.0f).cwiseMin(1.0f));
  });
  CHECK(c.supervised > 50);  // 89 of the 2500 when written
  CHECK(c.close > 200);      // 880
}

}  // namespace
}  // namespace uavnav::hybrid
