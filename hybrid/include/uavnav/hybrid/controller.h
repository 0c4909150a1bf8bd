#pragma once
/**
 * @file
 * The common interface of everything that flies the UAV, and two simple flyers.
 */

#include <cstdint>
#include <limits>
#include <memory>
#include <random>
#include <string>

#include "uavnav/hybrid/perceived_state.h"
#include "uavnav/policy/environment.h"

namespace uavnav::hybrid {

/**
 * What a controller decides from: what the UAV knows (no simulator), the flight's fixed facts,
 * the observation's frame (actions are read in it) and the observation written from the state.
 */
struct ControlInput {
  /** The perceived state. */
  const PerceivedState& state;
  /** Settings, flight volume, limits. */
  const FlightContext& context;
  /** The observation's frame: ActionFrame::VelocityCommandToAction turns a velocity into an action.
   */
  const ActionFrame& frame;
  /** The observation of `state` (ObservationBuilder). */
  const policy::Observation& observation;

  /** A world-frame velocity command as the action that flies it (clamped to the policy's box). */
  policy::Action ToAction(const Eigen::Vector3d& velocity) const {
    return frame.VelocityCommandToAction(context.config, velocity);
  }
};

/**
 * Maps what the UAV knows (ControlInput: the perceived state and its observation) to an action
 * in [-1, 1]³ (the policy's action space, read in the observation's frame). Trained policies,
 * the planning baselines, a straight-line flyer and a random flyer all implement it, so the
 * flight stack, evaluation and the safety supervisor treat them alike; none of them sees the
 * simulator. One instance per thread; Clone() makes more.
 */
class Controller {
 public:
  virtual ~Controller() = default;
  /** A short name for tables and logs, e.g. "straight". */
  virtual std::string name() const = 0;
  /**
   * Called at the start of a flight (after the env's Reset(seed)), before its first Act, with
   * the first perceived state. `seed` seeds any randomness of the controller.
   */
  virtual void Reset(const PerceivedState& state, const FlightContext& context, uint64_t seed) {
    (void)state;
    (void)context;
    (void)seed;
  }
  /** The action for the current step. May return non-finite values (the supervisor checks). */
  virtual policy::Action Act(const ControlInput& input) = 0;
  /** An independent copy with the same settings (for another evaluation thread). */
  virtual std::unique_ptr<Controller> Clone() const = 0;
  /**
   * How far from the UAV Act reads PerceivedState::tracks, metres: +inf (the default) for a
   * controller that reads every track, 0 for one that reads none (the observation's nearest
   * lists come from the state builder). The simulator fills the tracks this far (and no
   * farther) for it.
   */
  virtual double track_range_m() const { return std::numeric_limits<double>::infinity(); }
};

/**
 * Flies straight at the goal at the policy's speed limits, blind to obstacles: the velocity
 * command is the goal direction scaled so that no axis exceeds its limit.
 */
class StraightController : public Controller {
 public:
  std::string name() const override { return "straight"; }
  policy::Action Act(const ControlInput& input) override;
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<StraightController>(*this);
  }
  /** Blind to obstacles: no track. */
  double track_range_m() const override { return 0.0; }
};

/** Uniform random actions in [-1, 1]³, seeded by the episode seed (repeatable). */
class RandomController : public Controller {
 public:
  std::string name() const override { return "random"; }
  void Reset(const PerceivedState& state, const FlightContext& context, uint64_t seed) override;
  policy::Action Act(const ControlInput& input) override;
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<RandomController>(*this);
  }
  /** Blind to obstacles: no track. */
  double track_range_m() const override { return 0.0; }

 private:
  std::mt19937_64 rng_{0};
};

}  // namespace uavnav::hybrid
