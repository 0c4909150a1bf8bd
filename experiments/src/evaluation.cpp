#include "uavnav/experiments/evaluation.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "uavnav/experiments/benchmark.h"
#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/experiments/reference_path.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::experiments {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

nlohmann::ordered_json NumberOrNull(double x) {
  return std::isfinite(x) ? nlohmann::ordered_json(x) : nlohmann::ordered_json(nullptr);
}

}  // namespace

void EvaluationConfig::Validate() const {
  if (episodes < 1) {
    throw geometry::ConfigError("evaluation", "episodes",
                                "must be >= 1, got " + std::to_string(episodes));
  }
  if (threads < 1) {
    throw geometry::ConfigError("evaluation", "threads",
                                "must be >= 1, got " + std::to_string(threads));
  }
  if (record_episodes < 0) {
    throw geometry::ConfigError("evaluation", "record_episodes",
                                "must be >= 0, got " + std::to_string(record_episodes));
  }
  supervisor_config.Validate("supervisor");
}

EvaluationResult Evaluate(std::shared_ptr<const geometry::Scenario> scenario,
                          const hybrid::EnvConfig& env_config, const hybrid::Controller& controller,
                          const EvaluationConfig& config, const ProgressCallback& progress) {
  config.Validate();
  EvaluationResult result;
  result.episodes.resize(config.episodes);
  result.difficulty.resize(config.episodes);
  const geometry::DifficultySettings difficulty = DifficultySettingsFor(env_config);
  result.recordings.resize(std::min(config.record_episodes, config.episodes));
  const int threads = std::min(config.threads, config.episodes);
  std::vector<hybrid::SupervisorStats> stats(threads);
  std::vector<double> seconds(threads, 0.0);
  std::vector<long long> steps(threads, 0);
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex progress_mutex;
  // Reference length per layout index (deterministic, so whichever thread plans it first). A
  // layout another thread is planning is not planned twice nor waited for: the episode is
  // deferred (its reference filled in after the flights) and the thread flies on, so the two
  // threads plan different layouts side by side.
  std::map<uint64_t, double> references;
  std::set<uint64_t> planning;
  struct Deferred {
    int episode;
    uint64_t layout;
    std::shared_ptr<const geometry::Scenario> scene;  // for a recorded episode's waypoints
  };
  std::vector<Deferred> deferred;
  std::mutex reference_mutex;
  const bool per_layout = config.reference_per_layout;

  auto worker = [&](int w) {
    hybrid::UavNavEnv env(scenario, env_config);
    env.set_observations_written(false);  // the stack writes the one observation it decides on
    // Every method flies through the flight stack, on what the UAV perceives.
    std::optional<hybrid::SupervisorConfig> supervisor;
    if (config.supervisor) supervisor = config.supervisor_config;
    hybrid::FlightStack stack(controller.Clone(), supervisor);
    EpisodeRecorder recorder;
    for (int i = next++; i < config.episodes; i = next++) {
      const uint64_t seed = config.seed + static_cast<uint64_t>(i);
      const auto t0 = std::chrono::steady_clock::now();
      env.Reset(seed);
      // The difficulty is measurement, not flight: its time is left out of ms_per_step.
      const auto measure0 = std::chrono::steady_clock::now();
      result.difficulty[i] = geometry::MeasureDifficulty(env.world(), difficulty);
      const auto measured = std::chrono::steady_clock::now() - measure0;
      hybrid::ResetFlight(env, stack, seed);
      // Recording costs one branch per step when off.
      const bool record = i < static_cast<int>(result.recordings.size());
      if (record) recorder.Begin(env, seed);
      hybrid::SupervisorDecision decision;
      while (env.running()) {
        hybrid::FlyDecision(env, stack, record ? &decision : nullptr);
        if (record) recorder.Record(env, supervisor ? &decision : nullptr);
      }
      if (record) result.recordings[i] = recorder.Finish(env);
      seconds[w] +=
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0 - measured).count();
      steps[w] += env.episode_info().steps;
      result.episodes[i] = env.episode_info();
      if (per_layout) {
        const uint64_t layout = env.layout_index();
        std::unique_lock<std::mutex> lock(reference_mutex);
        auto found = references.find(layout);
        if (found == references.end() && planning.count(layout)) {
          deferred.push_back({i, layout, record ? env.scenario_ptr() : nullptr});
        } else {
          if (found == references.end()) {
            planning.insert(layout);
            lock.unlock();
            const double length = ReferencePathLength(env.scenario_ptr(), env_config);
            lock.lock();
            planning.erase(layout);
            found = references.emplace(layout, length).first;
          }
          result.episodes[i].reference_path_length_m = found->second;
          // A recorded episode shows its layout's reference (the same plan, remembered).
          if (record) {
            lock.unlock();
            result.recordings[i].reference_path_m =
                ReferenceWaypoints(env.scenario_ptr(), env_config);
          }
        }
      }
      const int finished = ++done;
      if (progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        progress(finished, config.episodes);
      }
    }
    if (stack.supervisor()) stats[w] = stack.supervisor()->stats();
  };
  if (threads == 1) {
    worker(0);
  } else {
    // A worker's exception (bad input met on a worker thread, e.g. a checkpoint whose input size
    // does not match the env) goes to the caller, as with one thread; the others stop early.
    std::exception_ptr first_error;
    std::mutex error_mutex;
    std::vector<std::thread> pool;
    for (int w = 0; w < threads; ++w) {
      pool.emplace_back([&, w] {
        try {
          worker(w);
        } catch (...) {
          std::lock_guard<std::mutex> lock(error_mutex);
          if (!first_error) first_error = std::current_exception();
          next = config.episodes;  // no new episodes for anyone
        }
      });
    }
    for (auto& t : pool) t.join();
    if (first_error) std::rethrow_exception(first_error);
  }
  for (const Deferred& d : deferred) {  // planned by the other thread meanwhile
    result.episodes[d.episode].reference_path_length_m = references.at(d.layout);
    if (d.scene) {
      result.recordings[d.episode].reference_path_m = ReferenceWaypoints(d.scene, env_config);
    }
  }
  // Difficulty against the reference path_length_ratio uses (the layout's, else the one given).
  for (int i = 0; i < config.episodes; ++i) {
    const double own_reference = result.episodes[i].reference_path_length_m;
    result.difficulty[i].reference_over_straight = geometry::ReferenceOverStraight(
        own_reference > 0 ? own_reference : config.reference_path_length_m,
        result.difficulty[i].straight_line_m);
  }
  double total_seconds = 0;
  long long total_steps = 0;
  for (int w = 0; w < threads; ++w) {
    result.supervisor.Merge(stats[w]);
    total_seconds += seconds[w];
    total_steps += steps[w];
  }
  result.metrics = ComputeMetrics(result.episodes, config.reference_path_length_m,
                                  total_steps > 0 ? 1e3 * total_seconds / total_steps : kNaN);
  return result;
}

geometry::DifficultySettings DifficultySettingsFor(const hybrid::EnvConfig& env) {
  geometry::DifficultySettings settings;
  settings.uav_radius_m = env.uav_radius_m;
  settings.uav_speed_limit_mps = env.max_horizontal_speed_mps;
  return settings;
}

Metrics ComputeMetrics(const std::vector<hybrid::EpisodeInfo>& episodes, double reference_length_m,
                       double ms_per_step) {
  Metrics m;
  m.episodes = static_cast<int>(episodes.size());
  m.ms_per_step = ms_per_step;
  if (episodes.empty()) return m;
  int success = 0, collision = 0, timeout = 0, violated = 0, interventions = 0;
  long long steps = 0, supervised = 0;
  double returns = 0, length = 0, ratio = 0, time = 0;
  int ratio_count = 0;
  std::vector<double> clearances;
  for (const hybrid::EpisodeInfo& e : episodes) {
    success += e.outcome == hybrid::Outcome::kSuccess;
    collision += e.outcome == hybrid::Outcome::kCollision;
    timeout += e.outcome == hybrid::Outcome::kTimeout;
    violated += e.safety_violated;
    interventions += e.supervisor_interventions;
    steps += e.steps;
    supervised += e.supervised_steps;
    returns += e.episode_return;
    clearances.push_back(e.min_clearance_m);
    if (e.outcome == hybrid::Outcome::kSuccess) {
      length += e.path_length_m;
      time += e.time_s;
      // The episode's own layout reference when known, else the evaluation's single one.
      const double reference =
          e.reference_path_length_m > 0 ? e.reference_path_length_m : reference_length_m;
      if (reference > 0) {
        ratio += e.path_length_m / reference;
        ++ratio_count;
      }
    }
  }
  const double n = static_cast<double>(episodes.size());
  m.success_rate = success / n;
  m.collision_rate = collision / n;
  m.timeout_rate = timeout / n;
  m.safety_violation_rate = violated / n;
  m.mean_return = returns / n;
  m.mean_path_length = success > 0 ? length / success : kNaN;
  m.mean_time_to_goal = success > 0 ? time / success : kNaN;
  m.path_length_ratio = ratio_count > 0 ? ratio / ratio_count : kNaN;
  std::sort(clearances.begin(), clearances.end());
  double sum = 0;
  for (double c : clearances) sum += c;
  m.min_clearance.mean = sum / n;
  m.min_clearance.min = clearances.front();
  // Nearest-rank 5th percentile.
  const size_t rank = static_cast<size_t>(std::ceil(0.05 * n));
  m.min_clearance.p5 = clearances[std::max<size_t>(rank, 1) - 1];
  m.interventions_per_episode = interventions / n;
  m.supervised_step_fraction = steps > 0 ? static_cast<double>(supervised) / steps : 0.0;
  return m;
}

nlohmann::ordered_json ToJson(const Metrics& m) {
  nlohmann::ordered_json j;
  j["episodes"] = m.episodes;
  j["success_rate"] = m.success_rate;
  j["collision_rate"] = m.collision_rate;
  j["safety_violation_rate"] = m.safety_violation_rate;
  j["timeout_rate"] = m.timeout_rate;
  j["mean_return"] = NumberOrNull(m.mean_return);
  j["mean_path_length"] = NumberOrNull(m.mean_path_length);
  j["path_length_ratio"] = NumberOrNull(m.path_length_ratio);
  j["mean_time_to_goal"] = NumberOrNull(m.mean_time_to_goal);
  j["min_clearance"] = {{"mean", NumberOrNull(m.min_clearance.mean)},
                        {"p5", NumberOrNull(m.min_clearance.p5)},
                        {"min", NumberOrNull(m.min_clearance.min)}};
  j["interventions_per_episode"] = m.interventions_per_episode;
  j["supervised_step_fraction"] = m.supervised_step_fraction;
  j["ms_per_step"] = NumberOrNull(m.ms_per_step);
  return j;
}

nlohmann::ordered_json ToJson(const hybrid::SupervisorStats& s) {
  nlohmann::ordered_json j;
  j["episodes"] = s.episodes;
  j["steps"] = s.steps;
  j["interventions"] = s.interventions;
  j["supervised_steps"] = s.supervised_steps;
  nlohmann::ordered_json maneuvers;
  for (int k = 0; k < hybrid::kNumManeuvers; ++k)
    maneuvers[ToString(static_cast<hybrid::Maneuver>(k))] = s.maneuver_steps[k];
  j["maneuver_steps"] = maneuvers;
  nlohmann::ordered_json triggers;
  for (int k = 1; k < 5; ++k)
    triggers[ToString(static_cast<hybrid::Trigger>(k))] = s.trigger_steps[k];
  j["trigger_steps"] = triggers;
  j["fallbacks"] = s.fallbacks;
  j["min_clearance"] = NumberOrNull(s.min_clearance_m);
  return j;
}

}  // namespace uavnav::experiments
