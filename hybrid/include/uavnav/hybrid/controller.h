#pragma once
/**
 * @file
 * The common interface of everything that flies the UAV, and two simple flyers.
 */

#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/policy/environment.h"

namespace uavnav::hybrid {

/**
 * Maps the environment's observation and state to an action in [-1, 1]³ (the policy's action
 * space; UavNavEnv::VelocityCommandToAction converts a velocity). Trained policies, the
 * planning baselines, a straight-line flyer and a random flyer all implement it, so evaluation
 * and the safety supervisor treat them alike. One instance per thread; Clone() makes more.
 */
class Controller {
 public:
  virtual ~Controller() = default;
  /** A short name for tables and logs, e.g. "straight". */
  virtual std::string name() const = 0;
  /** Called after env.Reset(seed), before the first Act of the episode. */
  virtual void Reset(const UavNavEnv& env, uint64_t seed) {
    (void)env;
    (void)seed;
  }
  /** The action for the current step. May return non-finite values (the supervisor checks). */
  virtual policy::Action Act(const UavNavEnv& env, const policy::Observation& observation) = 0;
  /** An independent copy with the same settings (for another evaluation thread). */
  virtual std::unique_ptr<Controller> Clone() const = 0;
};

/**
 * Flies straight at the goal at the policy's speed limits, blind to obstacles: the velocity
 * command is the goal direction scaled so that no axis exceeds its limit.
 */
class StraightController : public Controller {
 public:
  std::string name() const override { return "straight"; }
  policy::Action Act(const UavNavEnv& env, const policy::Observation& observation) override;
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<StraightController>(*this);
  }
};

/** Uniform random actions in [-1, 1]³, seeded by the episode seed (repeatable). */
class RandomController : public Controller {
 public:
  std::string name() const override { return "random"; }
  void Reset(const UavNavEnv& env, uint64_t seed) override;
  policy::Action Act(const UavNavEnv& env, const policy::Observation& observation) override;
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<RandomController>(*this);
  }

 private:
  std::mt19937_64 rng_{0};
};

}  // namespace uavnav::hybrid
