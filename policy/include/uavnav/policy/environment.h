#pragma once
/**
 * @file
 * The task interface every agent trains on (Gymnasium semantics).
 */

#include <Eigen/Core>
#include <cstdint>

namespace uavnav::policy {

/** An observation vector (float32, the networks' precision). */
using Observation = Eigen::VectorXf;
/** An action vector; every component in [-1, 1]. */
using Action = Eigen::VectorXf;

/** What one environment step returns. */
struct StepResult {
  Observation observation;  ///< the next observation
  double reward = 0.0;      ///< reward for the transition
  bool terminated = false;  ///< true terminal state: do not bootstrap through it
  bool truncated = false;   ///< time limit reached: bootstrap through it (not a terminal state)
};

/**
 * A sequential decision task with continuous actions in [-1, 1]^action_dim().
 *
 * Implement this for your own task and train any agent of this library on it; nothing here
 * depends on the UAV code. An episode starts with Reset(seed) and ends when Step returns
 * terminated or truncated. The same seed must give the same episode.
 */
class Environment {
 public:
  virtual ~Environment() = default;
  /** Number of observation components. */
  virtual int observation_dim() const = 0;
  /** Number of action components; actions are in [-1, 1]. */
  virtual int action_dim() const = 0;
  /** Starts a new episode determined by `seed` alone and returns its first observation. */
  virtual Observation Reset(uint64_t seed) = 0;
  /**
   * Applies one action and advances the task by one step.
   * @throws std::invalid_argument when the action has the wrong size or a non-finite entry.
   */
  virtual StepResult Step(const Eigen::Ref<const Action>& action) = 0;
};

}  // namespace uavnav::policy
