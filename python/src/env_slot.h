#pragma once
/** @file One environment as the Python classes run it: env, optional supervisor, seed sequence. */

#include <cstdint>
#include <memory>
#include <optional>

#include "uavnav/hybrid/simulated_flight.h"
#include "uavnav/hybrid/uav_nav_env.h"

namespace uavnav::python {

/** What one step (or reset) produced besides the observation, for `info`. */
struct StepReport {
  double reward = 0.0;
  bool terminated = false;
  bool truncated = false;
  /** Whether the supervisor flew this step (false without a supervisor and after a reset). */
  bool supervised = false;
  /** The maneuver flown (meaningful when supervised). */
  hybrid::Maneuver maneuver = hybrid::Maneuver::kTilt;
  /** Why the supervisor flew (kNone when it did not). */
  hybrid::Trigger trigger = hybrid::Trigger::kNone;
};

/**
 * A UavNavEnv with an optional SafetySupervisor and Gymnasium's seeding: Reset(seed) starts the
 * C++ episode `seed` (UavNavEnv::Reset(seed), identical to the CLI's episode `seed`); a reset
 * without a seed continues the slot's own sequence seed + stride, seed + 2·stride, ... (stride 1
 * for a single env, n in a VectorEnv of n, so that its envs never fly the same episode); the
 * first reset without any seed draws one from std::random_device, as Gymnasium does from OS
 * entropy. Not thread-safe; one slot per thread at a time.
 */
class EnvSlot {
 public:
  /**
   * @param supervisor when set, every step goes through a SafetySupervisor with this config.
   * @throws geometry::ConfigError for an invalid config.
   */
  EnvSlot(std::shared_ptr<const geometry::Scenario> scenario, const hybrid::EnvConfig& config,
          const std::optional<hybrid::SupervisorConfig>& supervisor, uint64_t stride);

  /** Starts episode `seed`, or the next of the sequence when empty; returns the seed used. */
  uint64_t Reset(std::optional<uint64_t> seed);
  /**
   * One step of `action` (3 entries), through the supervisor when there is one; writes the
   * observation to `observation` (observation_dim floats).
   * @throws std::invalid_argument for a non-finite action without a supervisor,
   * std::logic_error before Reset or after the episode ended (the env's messages).
   */
  StepReport Step(const float* action, float* observation);

  /** Copies the current observation to `observation`. */
  void WriteObservation(float* observation) const;

  hybrid::UavNavEnv& env() { return env_; }
  const hybrid::UavNavEnv& env() const { return env_; }
  const hybrid::SafetySupervisor* supervisor() const {
    return stack_ ? stack_->supervisor() : nullptr;
  }
  /** True once Reset was called. */
  bool was_reset() const { return was_reset_; }

 private:
  hybrid::UavNavEnv env_;
  // With a supervisor: the flight stack flying Python's actions (no controller of its own).
  std::unique_ptr<hybrid::FlightStack> stack_;
  uint64_t stride_;
  std::optional<uint64_t> next_seed_;
  bool was_reset_ = false;
  policy::Action action_{3};
};

}  // namespace uavnav::python
