// The env's `disturbances:` block (DESIGN §12): the block's reading and its errors, the preset,
// off = bit-identical, determinism by seed, and each perturbation against independent truth —
// latency as the truth of k steps ago, noise statistics, track-loss rates of the loss process,
// the first-order lag's closed form, the drawn gain, wind drift, the gusts' stationary σ and
// correlation, and the obstacle speed scale.
#include "uavnav/hybrid/disturbances.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::hybrid {
namespace {

using Eigen::Vector3d;

const std::string kRoot = std::string(UAVNAV_SOURCE_DIR) + "/";

std::shared_ptr<const geometry::Scenario> PaperTest() {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(kRoot + "configs/scenarios/paper_test.yaml"));
}

// An open 100 m box with one sphere bobbing far from the UAV (no collision, no wall nearby).
std::shared_ptr<const geometry::Scenario> OpenScene() {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: open\nbounds: {min: [0, 0, 0], max: [100, 100, 40]}\nmin_altitude: 0.5\n"
      "start: [50, 50, 20]\ngoal: [90, 90, 20]\nstatic_obstacles: []\n"
      "dynamic_obstacles:\n  - {name: bob, shape: sphere, radius: 1, trajectory: {type: vertical, "
      "center: [20, 80, 20], amplitude: 2, angular_speed: 0.5}}\n",
      "open"));
}

EnvConfig WithBlock(const std::string& block, ObservationType observation = ObservationType::kExtended27) {
  EnvConfig config = EnvConfigFromYaml("disturbances: " + block + "\n", "test");
  config.observation = observation;
  return config;
}

policy::Action A(float x, float y, float z) {
  policy::Action a(3);
  a << x, y, z;
  return a;
}

// A fixed open-loop action sequence (the same for every env compared).
policy::Action ActionAt(int t) {
  return A(std::sin(0.3f * t), std::cos(0.17f * t), 0.5f * std::sin(0.11f * t));
}

TEST_CASE("disturbances: the block reads numbers and ranges; off by default", "[env][disturbances]") {
  const EnvConfig none = EnvConfigFromYaml("dt: 0.1\n", "t");
  CHECK_FALSE(none.disturbances.Enabled());
  CHECK(FieldValues(none).count("disturbances.wind") == 0);  // fingerprints stay as they were
  const EnvConfig c = WithBlock("{wind: 1.5, position_noise: [0, 0.2], latency: [0, 2]}");
  CHECK(c.disturbances.Enabled());
  CHECK(c.disturbances.EstimatesState());
  CHECK(c.disturbances.wind.min == 1.5);
  CHECK(c.disturbances.wind.max == 1.5);
  CHECK(c.disturbances.position_noise.max == 0.2);
  CHECK(FieldValues(c).at("disturbances.position_noise") == "[0, 0.20000000000000001]");
  CHECK(FieldValues(c).at("disturbances.wind") == "1.5");
  // Vehicle and wind alone leave the perception the truth.
  CHECK_FALSE(WithBlock("{wind: 1, response_time: 0.3}").disturbances.EstimatesState());

  const DisturbanceConfig preset = LoadDisturbances(kRoot + "configs/disturbances/realistic.yaml");
  CHECK(preset.position_noise.min == 0.1);
  CHECK(preset.obstacle_position_noise.min == 0.2);
  CHECK(preset.latency.min == 1);
  CHECK(preset.response_time.min == 0.3);
  CHECK(preset.wind.min == 0.75);
  CHECK(preset.wind_gust.min == 0.5);
}

TEST_CASE("disturbances: every bad value is refused naming the key", "[env][disturbances]") {
  const auto error = [](const std::string& block) {
    try {
      WithBlock(block);
    } catch (const geometry::ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error("{windd: 1}"), Catch::Contains("disturbances.windd: unknown key"));
  CHECK_THAT(error("{wind: -1}"), Catch::Contains("disturbances.wind: must be >= 0"));
  CHECK_THAT(error("{ray_noise: [0.3, 0.1]}"), Catch::Contains("disturbances.ray_noise: needs min <= max"));
  CHECK_THAT(error("{latency: 1.5}"), Catch::Contains("disturbances.latency: must be a whole number"));
  CHECK_THAT(error("{track_loss: 1.5}"), Catch::Contains("disturbances.track_loss: must be <= 1"));
  CHECK_THAT(error("{obstacle_speed_scale: 0}"), Catch::Contains("obstacle_speed_scale: must be > 0"));
  CHECK_THAT(error("{wind_gust_time: 0}"), Catch::Contains("wind_gust_time: must be > 0"));
  CHECK_THAT(error("{track_loss_decisions: 0}"), Catch::Contains("track_loss_decisions: must be in [1, 1000]"));
  CHECK_THAT(error("{wind: [1, 2, 3]}"), Catch::Contains("disturbances.wind: expected a list of 2 numbers"));
  CHECK_THAT(error("{wind: {a: 1}}"), Catch::Contains("expected a number or [min, max]"));
  CHECK_THAT(error("[1, 2]"), Catch::Contains("disturbances: expected a map"));
}

// Flies `episodes` episodes of the open-loop actions; every observation and reward in order.
std::vector<double> Trace(const std::shared_ptr<const geometry::Scenario>& scene,
                          const EnvConfig& config, uint64_t seed, int steps) {
  UavNavEnv env(scene, config);
  std::vector<double> out;
  const policy::Observation first = env.Reset(seed);
  out.insert(out.end(), first.data(), first.data() + first.size());
  for (int t = 0; t < steps && env.running(); ++t) {
    const policy::StepResult r = env.Step(ActionAt(t));
    out.insert(out.end(), r.observation.data(), r.observation.data() + r.observation.size());
    out.push_back(r.reward);
  }
  return out;
}

TEST_CASE("disturbances: deterministic by seed, different across seeds", "[env][disturbances]") {
  EnvConfig config = WithBlock("{}", ObservationType::kRays);
  config.disturbances = LoadDisturbances(kRoot + "configs/disturbances/realistic.yaml");
  config.action_repeat = 5;
  const auto scene = PaperTest();
  const std::vector<double> a = Trace(scene, config, 7, 60);
  CHECK(a == Trace(scene, config, 7, 60));
  CHECK(a != Trace(scene, config, 8, 60));
  // The same seed without the block flies another (the perfect) episode.
  EnvConfig off = config;
  off.disturbances = DisturbanceConfig();
  CHECK(a != Trace(scene, off, 7, 60));
}

TEST_CASE("disturbances: latency k reads the truth of k physics steps ago", "[env][disturbances]") {
  // Open-loop actions: the latent env flies exactly what the perfect one flies.
  for (const ObservationType type : {ObservationType::kExtended27, ObservationType::kRays}) {
    EnvConfig perfect;
    perfect.observation = type;
    const EnvConfig late = WithBlock("{latency: 3}", type);
    UavNavEnv a(PaperTest(), perfect), b(PaperTest(), late);
    std::vector<policy::Observation> truth{a.Reset(5)};
    const policy::Observation b0 = b.Reset(5);
    CHECK(b0 == truth[0]);
    for (int t = 0; t < 80 && a.running(); ++t) {
      truth.push_back(a.Step(ActionAt(t)).observation);
      const policy::StepResult r = b.Step(ActionAt(t));
      REQUIRE(b.position() == a.position());  // the flight itself is not disturbed
      const int lagged = std::max(0, static_cast<int>(truth.size()) - 1 - 3);
      REQUIRE(r.observation == truth[lagged]);
    }
  }
}

TEST_CASE("disturbances: own-state noise has the configured sigma and no bias", "[env][disturbances]") {
  const double sigma = 0.5;
  UavNavEnv env(OpenScene(), WithBlock("{position_noise: 0.5, velocity_noise: 0.25}"));
  double sum = 0, sum_sq = 0, vsum_sq = 0;
  int n = 0;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    env.Reset(seed);
    for (int t = 0; t < 100 && env.running(); ++t) {
      env.Step(A(0.2f, 0.1f, 0.5f));
      const Vector3d e = env.perception().position - env.position();
      const Vector3d ev = env.perception().velocity - env.velocity();
      for (int i = 0; i < 3; ++i, ++n) {
        sum += e[i];
        sum_sq += e[i] * e[i];
        vsum_sq += ev[i] * ev[i];
      }
    }
  }
  REQUIRE(n == 6000);
  CHECK(std::abs(sum / n) < 4 * sigma / std::sqrt(n));  // mean 0 within 4 standard errors
  CHECK(std::sqrt(sum_sq / n) == Approx(sigma).epsilon(0.05));  // ±5 % (its std error ≈ 1 %)
  CHECK(std::sqrt(vsum_sq / n) == Approx(0.25).epsilon(0.05));
}

TEST_CASE("disturbances: track loss follows its process; static obstacles are never lost",
          "[env][disturbances]") {
  // One moving obstacle, seen (rays observation: the nearest moving ones) unless lost. A track
  // comes back for at least one decision, is lost again with probability p per decision, and
  // stays lost U{1..L} decisions: lost fraction = E[n] / (1/p + E[n]), E[n] = (L + 1) / 2.
  const double p = 0.3;
  const int L = 4;
  UavNavEnv env(OpenScene(), WithBlock("{track_loss: 0.3, track_loss_decisions: 4}",
                                       ObservationType::kRays));
  int lost = 0, decisions = 0;
  for (uint64_t seed = 0; seed < 40; ++seed) {
    env.Reset(seed);
    for (int t = 0; t < 200 && env.running(); ++t, ++decisions) {
      env.Step(A(0, 0, 0));
      lost += env.perception().num_nearest == 0;
    }
  }
  const double expected = 0.5 * (L + 1) / (1 / p + 0.5 * (L + 1));
  REQUIRE(decisions == 8000);
  CHECK(static_cast<double>(lost) / decisions == Approx(expected).margin(0.03));

  // With p = 1 every track is lost; paper_test's static obstacles (the map) stay perceived.
  UavNavEnv always(PaperTest(), WithBlock("{track_loss: 1}", ObservationType::kExtended27));
  always.Reset(3);
  CHECK(always.perception().tracks.empty());
  REQUIRE(always.perception().num_closest > 0);
  for (int k = 0; k < always.perception().num_closest; ++k) {
    CHECK(!PaperTest()->obstacles()[always.perception().closest[k].obstacle].dynamic);
  }
}

TEST_CASE("disturbances: a first-order lag follows its closed form", "[env][disturbances]") {
  // Far below the acceleration limit: v_n = c (1 − exp(−n dt / τ)) from rest.
  EnvConfig config = WithBlock("{response_time: 0.5}");
  config.max_accel_mps2 = 1000;
  UavNavEnv env(OpenScene(), config);
  env.Reset(1);
  const double c = 1.5 * static_cast<double>(0.4f);  // the action is a float
  for (int n = 1; n <= 20; ++n) {
    env.Step(A(0.4f, 0, 0));
    CHECK(env.velocity().x() == Approx(c * (1 - std::exp(-n * 0.1 / 0.5))).epsilon(1e-12));
  }
  // A gain error scales the reached velocity by the episode's drawn factor in [0.8, 1.2].
  UavNavEnv gained(OpenScene(), WithBlock("{command_gain_error: 0.2}"));
  gained.Reset(4);
  for (int n = 0; n < 10; ++n) gained.Step(A(0.4f, -0.4f, 0));
  const Vector3d g = gained.disturbance().level().command_gain;
  CHECK(g.x() != 1.0);
  for (int i = 0; i < 3; ++i) CHECK(std::abs(g[i] - 1.0) <= 0.2);
  CHECK(gained.velocity().x() == Approx(c * g.x()).epsilon(1e-12));
  CHECK(gained.velocity().y() == Approx(-c * g.y()).epsilon(1e-12));
}

TEST_CASE("disturbances: a mean wind drifts a hovering UAV at its speed", "[env][disturbances]") {
  EnvConfig config = WithBlock("{wind: 0.8}");
  UavNavEnv env(OpenScene(), config);
  env.Reset(2);
  const Vector3d w = env.disturbance().level().mean_wind;
  CHECK(w.norm() == Approx(0.8));
  CHECK(w.z() == 0.0);
  const Vector3d start = env.position();
  // Action (0, 0, 0) commands vx = vy = 0 (and a climb): no horizontal motion of its own.
  for (int n = 0; n < 30; ++n) env.Step(A(0, 0, 0));
  CHECK((env.position() - start).head<2>().isApprox(30 * 0.1 * w.head<2>(), 1e-9));
  CHECK(env.ground_velocity().head<2>().isApprox(w.head<2>(), 1e-12));
}

TEST_CASE("disturbances: gusts have their stationary sigma and correlation time", "[env][disturbances]") {
  DisturbanceConfig config;
  config.wind_gust = DisturbanceRange::Fixed(0.5);
  config.wind_gust_time_s = 2.0;
  DisturbanceProcess process(config, 11);
  const double dt = 0.1;
  const int lag = 20;  // = T / dt
  std::vector<double> x;
  for (int n = 0; n < 400000; ++n) {
    process.AdvanceWind(dt);
    x.push_back(process.wind().x());
  }
  double sum_sq = 0, cross = 0;
  for (size_t n = 0; n < x.size(); ++n) {
    sum_sq += x[n] * x[n];
    if (n >= lag) cross += x[n] * x[n - lag];
  }
  const double var = sum_sq / x.size();
  CHECK(std::sqrt(var) == Approx(0.5).epsilon(0.05));  // 40000 s ≈ 10000 correlation times
  CHECK(cross / (x.size() - lag) / var == Approx(std::exp(-1.0)).margin(0.05));
}

TEST_CASE("disturbances: the obstacle speed scale runs trajectories faster", "[env][disturbances]") {
  const auto scene = OpenScene();
  geometry::World plain(scene, 0.3), fast(scene, 0.3);
  geometry::EpisodeSample sample;
  sample.active_dynamic = {0};
  sample.phase_s = {1.3};
  plain.SetEpisode(sample);
  fast.SetEpisode(sample);
  fast.SetObstacleSpeedScale(2.0);
  const int i = scene->dynamic_index(0);
  for (const double t : {0.0, 0.7, 3.1, 10.0}) {
    plain.SetTime(2 * t);
    fast.SetTime(t);
    CHECK(fast.ObstaclePosition(i).isApprox(plain.ObstaclePosition(i), 1e-12));
    CHECK(fast.ObstacleVelocity(i).isApprox(2 * plain.ObstacleVelocity(i), 1e-12));
  }
  CHECK_THROWS_AS(fast.SetObstacleSpeedScale(0.0), geometry::ConfigError);
  // In the env: the level says 1.5 and the obstacle is where the 1.5-times clock has it.
  UavNavEnv env(scene, WithBlock("{obstacle_speed_scale: 1.5}"));
  env.Reset(0);
  CHECK(env.disturbance().level().obstacle_speed_scale == 1.5);
  for (int n = 0; n < 10; ++n) env.Step(A(0, 0, 0));
  const double phase = env.world().trajectory(i).params().phase_s * 1.5;  // the unscaled phase
  const geometry::Trajectory base = scene->obstacles()[i].trajectory.WithPhase(phase);
  CHECK(env.world().ObstaclePosition(i).isApprox(base.Position(1.5 * env.time()), 1e-9));
}

}  // namespace
}  // namespace uavnav::hybrid
