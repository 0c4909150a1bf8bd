#pragma once
/**
 * @file
 * The paper's decaying ε-greedy + Gaussian-noise exploration and the LambdaLR schedule.
 */

#include <Eigen/Core>
#include <cstdint>
#include <string>

#include "uavnav/policy/environment.h"
#include "uavnav/policy/random.h"

namespace uavnav::policy {

/** Exploration per episode k (paper §3.2 and Table 2). */
struct ExplorationConfig {
  /** ε_0: probability of a uniform random action in episode 0 (Table 2: 0.5). */
  double epsilon_initial = 0.5;
  /** ε_min: floor of the decayed ε (Table 2: 0.01). */
  double epsilon_min = 0.01;
  /** ε decay per episode: ε_k = max(ε_min, ε_0 · decay^k) (Table 2: 0.995). */
  double epsilon_decay = 0.995;
  /** σ_0: standard deviation of the Gaussian noise added to policy actions in episode 0. */
  double noise_sigma0 = 0.1;
  /** Floor of the decayed noise σ. */
  double noise_sigma_min = 0.0;
  /** σ decay per episode: σ_k = max(σ_min, σ_0 · decay^k). */
  double noise_decay = 0.995;

  /** @throws std::invalid_argument naming the first bad field and its value. */
  void Validate() const;
};

/** Decaying ε-greedy with decaying Gaussian action noise. Stateless: a function of k. */
class ExplorationSchedule {
 public:
  /** @throws std::invalid_argument on an invalid config. */
  explicit ExplorationSchedule(const ExplorationConfig& config = {});
  /** ε_k = max(ε_min, ε_0 · decay^k). */
  double epsilon(int64_t episode) const;
  /** σ_k = max(σ_min, σ_0 · decay^k). */
  double noise_sigma(int64_t episode) const;
  /**
   * Turns the policy's action into the executed one, in place: with probability ε_k a uniform
   * random action in [-1, 1]^n, else action + N(0, σ_k² I), clipped to [-1, 1].
   */
  void Perturb(int64_t episode, Rng& rng, Eigen::Ref<Action> action) const;
  /** The configuration. */
  const ExplorationConfig& config() const { return config_; }

 private:
  ExplorationConfig config_;
};

/** LambdaLR-style learning-rate schedule: lr_k = lr_0 · λ(k), k the episode. */
struct LrScheduleConfig {
  /** "exponential": λ = max(floor, decay^k); "linear": λ = max(floor, 1 - k / linear_episodes);
   *  "constant": λ = 1. */
  std::string type = "exponential";
  /** Per-episode factor of the exponential schedule. */
  double decay = 0.999;
  /** Lower bound of λ (exponential and linear). */
  double floor = 0.1;
  /** Episodes over which the linear schedule falls from 1 to 0 (before the floor). */
  double linear_episodes = 2000.0;

  /** @throws std::invalid_argument naming the first bad field and its value. */
  void Validate() const;
};

/** λ(k) of a LrScheduleConfig. */
class LrSchedule {
 public:
  /** @throws std::invalid_argument on an invalid config. */
  explicit LrSchedule(const LrScheduleConfig& config = {});
  /** The multiplier λ(k) > 0 for episode k. */
  double Lambda(int64_t episode) const;
  /** The configuration. */
  const LrScheduleConfig& config() const { return config_; }

 private:
  LrScheduleConfig config_;
};

}  // namespace uavnav::policy
