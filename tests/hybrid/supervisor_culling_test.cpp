// The supervisor's culled predictions against the same supervisor computing every clearance
// (set_exhaustive), decision by decision on the same env states: the same trigger, maneuver,
// command, chosen clearance and fallback, to the bit; over the fixed, generated and mission
// scenarios, both prediction models and several horizons and ranges; and whole supervised
// episodes side by side.
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <random>
#include <string>

#include "same_bits.h"
#include "uavnav/core/random.h"
#include "uavnav/geometry/random_map.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/simulated_flight.h"

namespace uavnav::hybrid {
namespace {

using testing::SameBits;
using testing::SameVector;

std::shared_ptr<const geometry::Scenario> Load(const std::string& file) {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(std::string(UAVNAV_SOURCE_DIR "/configs/scenarios/") + file));
}

EnvConfig Env(const std::string& file) {
  return LoadEnvConfig(std::string(UAVNAV_SOURCE_DIR "/configs/env/") + file);
}

struct Coverage {
  int supervised = 0;         // decisions that took over
  int predicted = 0;          // of them, by the predicted trigger
  int stopped_early = 0;      // maneuvers whose culled prediction stopped before its exact value
  int not_predicted = 0;      // maneuvers left out (they leave the volume, another does not)
  int fallbacks = 0;
};

// Compares one decision of the culled and the exhaustive supervisor.
void CheckSame(const SupervisorDecision& a, const SupervisorDecision& b, Coverage* coverage) {
  REQUIRE(a.trigger == b.trigger);
  REQUIRE(a.intervention_started == b.intervention_started);
  if (!a.supervising()) return;
  REQUIRE(a.maneuver == b.maneuver);
  REQUIRE(SameVector(a.velocity_command, b.velocity_command));
  REQUIRE(SameBits(a.chosen_clearance, b.chosen_clearance));
  REQUIRE(a.fallback == b.fallback);
  ++coverage->supervised;
  coverage->predicted += a.trigger == Trigger::kPredicted;
  coverage->fallbacks += a.fallback;
  const int chosen = static_cast<int>(a.maneuver);
  REQUIRE(SameBits(a.predicted_clearance[chosen], b.predicted_clearance[chosen]));
  for (int k = 0; k < kNumManeuvers; ++k) {
    const double culled = a.predicted_clearance[k], exact = b.predicted_clearance[k];
    if (std::isnan(culled)) {
      ++coverage->not_predicted;
      continue;
    }
    if (SameBits(culled, exact)) continue;
    // Stopped early: at or above its exact minimum and at or below the chosen one's.
    ++coverage->stopped_early;
    CHECK(culled >= exact);
    CHECK(culled <= a.chosen_clearance);
  }
}

// Flies episodes with both supervisors deciding before every physics substep of the same env;
// the culled one's decision is flown. Actions: toward the goal or toward an obstacle with
// noise (many takeovers), occasionally NaN.
Coverage FlyBoth(const std::string& scenario_file, const std::string& env_file,
                 const SupervisorConfig& config, uint64_t first_seed, int decisions,
                 bool disturbed = false) {
  EnvConfig env_config = Env(env_file);
  if (disturbed) {
    env_config.disturbances =
        LoadDisturbances(UAVNAV_SOURCE_DIR "/configs/disturbances/realistic.yaml");
  }
  UavNavEnv env(Load(scenario_file), env_config);
  SafetySupervisor culled(config), exhaustive(config);
  exhaustive.set_exhaustive(true);
  std::mt19937_64 rng(first_seed);
  Coverage coverage;
  uint64_t seed = first_seed;
  int target = -1;
  const auto reset = [&] {
    env.Reset(seed++);
    culled.Reset();
    exhaustive.Reset();
    const auto& active = env.world().active();
    target = seed % 2 ? -1 : active[static_cast<size_t>(core::UniformUnit(rng) * active.size())];
  };
  reset();
  policy::Action action(3);
  const UavNavEnv::SubstepHook hook = [&](const UavNavEnv& e, UavNavEnv::SubstepCommand* cmd) {
    const SupervisorDecision a = hybrid::DecideIn(e, culled, action);
    const SupervisorDecision b = hybrid::DecideIn(e, exhaustive, action);
    CheckSame(a, b, &coverage);
    if (a.supervising()) {
      cmd->velocity = a.velocity_command;
      cmd->limits = e.emergency_limits();
    }
  };
  for (int d = 0; d < decisions; ++d) {
    INFO("decision " << d << ", seed " << seed - 1);
    const Eigen::Vector3d aim = target < 0 ? env.goal() : env.world().ObstaclePosition(target);
    Eigen::Vector3f a = env.VelocityCommandToAction(2.0 * (aim - env.position()).normalized());
    for (int i = 0; i < 3; ++i) {
      const float noise = static_cast<float>(0.8 * core::UniformUnit(rng) - 0.4);
      action[i] = std::clamp(a[i] + noise, -1.0f, 1.0f);
    }
    if (core::UniformUnit(rng) < 0.01) action[1] = NAN;
    const policy::StepResult r =
        action.allFinite() ? env.Step(action, hook)
                           : env.StepVelocityCommand(Eigen::Vector3d::Zero(), env.policy_limits(),
                                                     hook);
    if (r.terminated || r.truncated) reset();
  }
  return coverage;
}

TEST_CASE("Culled supervisor decisions equal the exhaustive ones", "[supervisor][culling]") {
  SupervisorConfig oracle;
  oracle.prediction = PredictionMode::kOracle;
  SupervisorConfig short_range;  // many obstacles near the range: the exact test decides
  short_range.prediction_range_m = 3.0;
  short_range.horizon_s = 0.5;
  SupervisorConfig long_horizon;
  long_horizon.horizon_s = 2.0;
  long_horizon.retreat_blend = 0.0;
  // On the truth with realistic disturbances: wind and lag move the UAV, the obstacles fly
  // 25 % faster than their files (the speed bounds must follow).
  SupervisorConfig truth;
  truth.view = SupervisorView::kTruth;
  struct Case {
    const char* scenario;
    const char* env;
    SupervisorConfig config;
    bool disturbed = false;
  };
  const Case cases[] = {
      {"paper_test.yaml", "hybrid.yaml", SupervisorConfig{}},
      {"paper_test.yaml", "hybrid.yaml", oracle},
      {"paper_test.yaml", "hybrid_extended27.yaml", short_range},
      {"paper_test.yaml", "navigator.yaml", long_horizon},
      {"generated_test.yaml", "general_rays.yaml", SupervisorConfig{}},
      {"generated_test.yaml", "hybrid.yaml", oracle},
      {"missions_test.yaml", "navigator.yaml", SupervisorConfig{}},
      {"missions_test.yaml", "navigator_world.yaml", short_range},
      {"paper_test.yaml", "hybrid.yaml", truth, true},
      {"generated_test.yaml", "general_rays.yaml", truth, true},
  };
  Coverage total;
  for (const Case& c : cases) {
    INFO(c.scenario << " " << c.env);
    const Coverage one = FlyBoth(c.scenario, c.env, c.config, 500, 1500, c.disturbed);
    CHECK(one.supervised > 100);
    total.supervised += one.supervised;
    total.predicted += one.predicted;
    total.stopped_early += one.stopped_early;
    total.not_predicted += one.not_predicted;
    total.fallbacks += one.fallbacks;
  }
  // Every culled path was taken: predicted triggers, early stops, maneuvers left out.
  CHECK(total.predicted > 100);
  CHECK(total.stopped_early > 1000);
  CHECK(total.not_predicted > 10);
}

TEST_CASE("Culled decisions equal the exhaustive ones when a maneuver leaving the volume wins",
          "[supervisor][culling]") {
  // On the floor under a descending box (supervisor_test.cpp): climb, the one maneuver that
  // stays inside, flies into it; the turns, which leave through the floor, are predicted and
  // flown. Drop phases over a period, so that the box meets the UAV at every stage.
  int supervised = 0, leaving_flown = 0;
  for (int k = 0; k < 20; ++k) {
    const std::string yaml =
        "name: floor\nstart: [10, 30, 0.5]\ngoal: [50, 30, 0.5]\ndynamic_obstacles:\n  - {name: "
        "dropping, shape: box, size: [1.75, 2.125, 1.625], trajectory: {type: vertical, center: "
        "[25, 30, 4.625], amplitude: 2.125, angular_speed: 0.6, phase: " +
        std::to_string(0.5 * k) + "}}\n";
    UavNavEnv env(
        std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(yaml, "floor")),
        EnvConfig{});
    env.Reset(0);
    SafetySupervisor culled{SupervisorConfig{}}, exhaustive{SupervisorConfig{}};
    exhaustive.set_exhaustive(true);
    culled.Reset();
    exhaustive.Reset();
    Coverage coverage;
    policy::Action action(3);
    const UavNavEnv::SubstepHook hook = [&](const UavNavEnv& e, UavNavEnv::SubstepCommand* cmd) {
      const SupervisorDecision a = hybrid::DecideIn(e, culled, action);
      const SupervisorDecision b = hybrid::DecideIn(e, exhaustive, action);
      CheckSame(a, b, &coverage);
      const double climb = b.predicted_clearance[static_cast<int>(Maneuver::kClimb)];
      leaving_flown += a.supervising() && a.maneuver != Maneuver::kClimb && !(climb > 0) &&
                       a.chosen_clearance > climb;
      if (a.supervising()) {
        cmd->velocity = a.velocity_command;
        cmd->limits = e.emergency_limits();
      }
    };
    while (env.running()) {
      const Eigen::Vector3f a =
          env.VelocityCommandToAction(2.0 * (env.goal() - env.position()).normalized());
      for (int i = 0; i < 3; ++i) action[i] = a[i];
      env.Step(action, hook);
    }
    INFO("phase " << 0.5 * k);
    CHECK(env.episode_info().outcome == Outcome::kSuccess);
    supervised += coverage.supervised;
  }
  CHECK(supervised > 50);
  CHECK(leaving_flown > 10);
}

TEST_CASE("Supervised episodes fly the same with and without culling", "[supervisor][culling]") {
  const auto scenario = Load("paper_test.yaml");
  UavNavEnv env_a(scenario, Env("hybrid.yaml")), env_b(scenario, Env("hybrid.yaml"));
  env_b.set_exhaustive_clearances(true);
  SafetySupervisor culled{SupervisorConfig{}}, exhaustive{SupervisorConfig{}};
  exhaustive.set_exhaustive(true);
  uint64_t seed = 0;
  const auto reset = [&] {
    env_a.Reset(seed);
    env_b.Reset(seed++);
    culled.Reset();
    exhaustive.Reset();
  };
  reset();
  for (int d = 0; d < 5000; ++d) {
    // Straight at the goal: the obstacles on the line make the supervisor take over.
    const Eigen::Vector3d to_goal = env_a.goal() - env_a.position();
    const policy::Action action = env_a.VelocityCommandToAction(2.0 * to_goal.normalized());
    SupervisorDecision da, db;
    const policy::StepResult a = SupervisedStep(env_a, culled, action, &da);
    const policy::StepResult b = SupervisedStep(env_b, exhaustive, action, &db);
    REQUIRE(std::memcmp(a.observation.data(), b.observation.data(),
                        sizeof(float) * a.observation.size()) == 0);
    REQUIRE(SameBits(a.reward, b.reward));
    REQUIRE(a.terminated == b.terminated);
    REQUIRE(da.trigger == db.trigger);
    REQUIRE(SameVector(da.velocity_command, db.velocity_command));
    if (a.terminated || a.truncated) {
      REQUIRE(env_a.episode_info().outcome == env_b.episode_info().outcome);
      REQUIRE(SameBits(env_a.episode_info().episode_return, env_b.episode_info().episode_return));
      reset();
    }
  }
  const SupervisorStats& sa = culled.stats();
  const SupervisorStats& sb = exhaustive.stats();
  CHECK(sa.supervised_steps > 500);
  CHECK(sa.steps == sb.steps);
  CHECK(sa.supervised_steps == sb.supervised_steps);
  CHECK(sa.interventions == sb.interventions);
  CHECK(sa.maneuver_steps == sb.maneuver_steps);
  CHECK(sa.trigger_steps == sb.trigger_steps);
  CHECK(sa.fallbacks == sb.fallbacks);
  CHECK(SameBits(sa.min_clearance_m, sb.min_clearance_m));
}

TEST_CASE("Decisions on the truth's ranged tracks equal those on every track (large map)",
          "[supervisor][culling][index]") {
  // 1500 static and 300 moving obstacles over 300 m: most tracks are far from the UAV, so the
  // truth view's tracks (SafetySupervisor::TrackRange) are a small part of TrackAll's.
  geometry::RandomMapSpec spec;
  spec.num_static = 1500;
  spec.num_moving = 300;
  spec.side_m = 300.0;
  spec.mission_m = 220.0;
  spec.seed = 3301;
  UavNavEnv env(geometry::RandomMapScenario(spec), Env("navigator.yaml"));
  SupervisorConfig oracle;
  oracle.prediction = PredictionMode::kOracle;
  SupervisorConfig short_range;
  short_range.prediction_range_m = 3.0;
  for (const SupervisorConfig& config : {SupervisorConfig{}, oracle, short_range}) {
    SafetySupervisor ranged(config), every(config);
    std::mt19937_64 rng(77);
    int supervised = 0, predicted = 0;
    size_t ranged_tracks = 0, all_tracks = 0;
    uint64_t seed = 10;
    env.Reset(seed);
    policy::Action action(3);
    const UavNavEnv::SubstepHook hook = [&](const UavNavEnv& e, UavNavEnv::SubstepCommand* cmd) {
      const double range =
          ranged.TrackRange(e.ground_velocity(), e.flight_context(), e.world().max_speed_bound());
      const PerceivedState near = e.true_perception(range);  // copies: the env refills them
      const PerceivedState all = e.true_perception();
      REQUIRE(std::isinf(all.tracks_range_m));
      ranged_tracks += near.tracks.size();
      all_tracks += all.tracks.size();
      const SupervisorDecision a =
          ranged.Decide(near, e.flight_context(), ProposedVelocity(e.frame(), e.config(), action));
      const SupervisorDecision b = every.Decide(all, e.flight_context(), ProposedVelocity(e.frame(), e.config(), action));
      REQUIRE(a.trigger == b.trigger);
      REQUIRE(a.maneuver == b.maneuver);
      REQUIRE(SameVector(a.velocity_command, b.velocity_command));
      REQUIRE(SameBits(a.chosen_clearance, b.chosen_clearance));
      for (int k = 0; k < kNumManeuvers; ++k) {
        REQUIRE(SameBits(a.predicted_clearance[k], b.predicted_clearance[k]));
      }
      supervised += a.supervising();
      predicted += a.trigger == Trigger::kPredicted;
      if (a.supervising()) {
        cmd->velocity = a.velocity_command;
        cmd->limits = e.emergency_limits();
      }
    };
    // Toward the nearest moving obstacle with noise: many takeovers, many tracks near.
    for (int d = 0; d < 1500; ++d) {
      const PerceivedState& s = env.true_perception();
      Eigen::Vector3d aim = env.goal();
      double nearest = 1e9;
      for (const geometry::TrackedObstacle& t : s.tracks) {
        const double dist = (t.center - env.position()).norm();
        if (dist < nearest) nearest = dist, aim = t.center;
      }
      Eigen::Vector3f a = env.VelocityCommandToAction(2.0 * (aim - env.position()).normalized());
      for (int i = 0; i < 3; ++i) {
        const float noise = static_cast<float>(0.8 * core::UniformUnit(rng) - 0.4);
        action[i] = std::clamp(a[i] + noise, -1.0f, 1.0f);
      }
      const policy::StepResult r = env.Step(action, hook);
      if (r.terminated || r.truncated) env.Reset(++seed);
    }
    CHECK(supervised > 100);
    CHECK(predicted > 10);
    CHECK(ranged_tracks * 3 < all_tracks);  // the ranged view is a small part (about 1/5 here)
  }
}

}  // namespace
}  // namespace uavnav::hybrid
