// The env's culled clearance pass against the same env computing every exact clearance
// (set_exhaustive_clearances): two envs side by side, the same seeds and actions, every
// observation float, reward, flag and episode statistic compared bit for bit, over the shipped
// env configs (every observation type) on the fixed, generated and mission scenarios.
#include <catch2/catch.hpp>
#include <cstring>
#include <memory>
#include <random>
#include <string>

#include "same_bits.h"
#include "uavnav/core/random.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

using testing::SameBits;

bool SameObservation(const policy::Observation& a, const policy::Observation& b) {
  return a.size() == b.size() &&
         std::memcmp(a.data(), b.data(), sizeof(float) * static_cast<size_t>(a.size())) == 0;
}

bool SameInfo(const EpisodeInfo& a, const EpisodeInfo& b) {
  bool same = a.outcome == b.outcome && a.seed == b.seed && a.layout_index == b.layout_index &&
              a.steps == b.steps && SameBits(a.episode_return, b.episode_return) &&
              SameBits(a.path_length_m, b.path_length_m) && SameBits(a.time_s, b.time_s) &&
              SameBits(a.min_clearance_m, b.min_clearance_m) &&
              a.safety_violated == b.safety_violated &&
              a.safety_violation_steps == b.safety_violation_steps &&
              a.supervisor_interventions == b.supervisor_interventions &&
              a.supervised_steps == b.supervised_steps &&
              SameBits(a.final_goal_distance_m, b.final_goal_distance_m);
  for (int i = 0; i < 3; ++i) same = same && SameBits(a.final_position[i], b.final_position[i]);
  return same;
}

bool SameNearest(const UavNavEnv& a, const UavNavEnv& b) {
  if (a.num_nearest() != b.num_nearest()) return false;
  for (int k = 0; k < a.num_nearest(); ++k) {
    const auto& x = a.nearest_clearances()[k];
    const auto& y = b.nearest_clearances()[k];
    if (x.obstacle != y.obstacle || !SameBits(x.distance_m, y.distance_m)) return false;
    for (int i = 0; i < 3; ++i) {
      if (!SameBits(x.nearest_point[i], y.nearest_point[i])) return false;
    }
  }
  return SameBits(a.min_clearance(), b.min_clearance());
}

struct Coverage {
  int decisions = 0;
  int in_caution_band = 0;  // decisions ending with min clearance < caution distance
  int collisions = 0;
};

// Flies `decisions` decisions in both envs; episodes in turn: uniform random actions, toward
// the goal with noise, toward one of the obstacles with noise (close passes, contacts).
Coverage FlySideBySide(const std::string& scenario_file, const std::string& env_file,
                       uint64_t first_seed, int decisions, bool disturbed = false) {
  const auto scenario = std::make_shared<const geometry::Scenario>(geometry::Scenario::LoadFile(
      std::string(UAVNAV_SOURCE_DIR "/configs/scenarios/") + scenario_file));
  EnvConfig config = LoadEnvConfig(std::string(UAVNAV_SOURCE_DIR "/configs/env/") + env_file);
  if (disturbed) {
    config.disturbances =
        LoadDisturbances(UAVNAV_SOURCE_DIR "/configs/disturbances/realistic.yaml");
  }
  UavNavEnv culled(scenario, config), exhaustive(scenario, config);
  exhaustive.set_exhaustive_clearances(true);
  std::mt19937_64 rng(first_seed);
  Coverage coverage;
  uint64_t seed = first_seed;
  int mode = 0;
  int target = -1;
  const auto reset = [&] {
    REQUIRE(SameObservation(culled.Reset(seed), exhaustive.Reset(seed)));
    REQUIRE(SameNearest(culled, exhaustive));
    REQUIRE(SameInfo(culled.episode_info(), exhaustive.episode_info()));
    mode = static_cast<int>(seed++ % 3);
    const auto& active = culled.world().active();
    target = active[static_cast<size_t>(core::UniformUnit(rng) * active.size())];
  };
  reset();
  for (int d = 0; d < decisions; ++d) {
    Eigen::Vector3f a;
    for (int i = 0; i < 3; ++i) a[i] = static_cast<float>(2.0 * core::UniformUnit(rng) - 1.0);
    if (mode > 0) {
      const Eigen::Vector3d aim =
          mode == 1 ? culled.goal() : culled.world().ObstaclePosition(target);
      a = culled.VelocityCommandToAction(2.0 * (aim - culled.position()).normalized()) + 0.4f * a;
    }
    const policy::Action action = a.cwiseMax(-1.0f).cwiseMin(1.0f);
    const policy::StepResult x = culled.Step(action);
    const policy::StepResult y = exhaustive.Step(action);
    INFO("decision " << d << ", seed " << seed - 1);
    REQUIRE(SameObservation(x.observation, y.observation));
    REQUIRE(SameBits(x.reward, y.reward));
    REQUIRE(x.terminated == y.terminated);
    REQUIRE(x.truncated == y.truncated);
    REQUIRE(SameBits(culled.last_reward_terms().obstacle, exhaustive.last_reward_terms().obstacle));
    REQUIRE(SameNearest(culled, exhaustive));
    REQUIRE(SameInfo(culled.episode_info(), exhaustive.episode_info()));
    ++coverage.decisions;
    coverage.in_caution_band += culled.min_clearance() < config.caution_distance_m;
    if (x.terminated || x.truncated) {
      coverage.collisions += culled.episode_info().outcome == Outcome::kCollision;
      reset();
    }
  }
  return coverage;
}

TEST_CASE("Culled clearances fly the fixed scenario bit for bit", "[env][culling]") {
  for (const char* env_file : {"paper.yaml", "hybrid.yaml", "hybrid_extended27.yaml",
                               "hybrid_rays.yaml", "navigator.yaml", "navigator_world.yaml"}) {
    INFO(env_file);
    const Coverage c = FlySideBySide("paper_test.yaml", env_file, 100, 3000);
    CHECK(c.in_caution_band > 100);
    CHECK(c.collisions > 2);
  }
}

TEST_CASE("Culled clearances fly generated layouts bit for bit", "[env][culling]") {
  // Seeds 1000000.. span a few layouts (episodes_per_layout 10).
  for (const char* env_file : {"general_extended27.yaml", "general_rays.yaml", "hybrid.yaml"}) {
    INFO(env_file);
    const Coverage c = FlySideBySide("generated_test.yaml", env_file, 1000000, 2500);
    CHECK(c.in_caution_band > 50);
  }
}

TEST_CASE("Culled clearances fly mission layouts bit for bit", "[env][culling]") {
  for (const char* env_file : {"navigator.yaml", "navigator_world.yaml", "general_rays.yaml"}) {
    INFO(env_file);
    const Coverage c = FlySideBySide("missions_test.yaml", env_file, 2000000, 2500);
    CHECK(c.in_caution_band > 50);
  }
}

TEST_CASE("Culled clearances fly disturbed episodes bit for bit", "[env][culling]") {
  // Noise, latency, lag, wind and obstacles 25 % faster than their files (realistic.yaml).
  struct Case {
    const char* scenario;
    const char* env;
    uint64_t seed;
  };
  for (const Case& c : {Case{"paper_test.yaml", "hybrid.yaml", 100},
                        Case{"generated_test.yaml", "general_rays.yaml", 1000000},
                        Case{"missions_test.yaml", "navigator.yaml", 2000000}}) {
    INFO(c.scenario << " " << c.env);
    const Coverage coverage = FlySideBySide(c.scenario, c.env, c.seed, 2000, true);
    CHECK(coverage.in_caution_band > 50);
  }
}

}  // namespace
}  // namespace uavnav::hybrid
