#pragma once
/**
 * @file
 * The planning baselines as Controllers, and the controller factory of the CLI.
 */

#include <memory>
#include <string>
#include <vector>

#include "uavnav/hybrid/controller.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/planning/potential_field.h"
#include "uavnav/planning/rrt_star_tracker.h"

namespace uavnav::hybrid {

/**
 * planning::PotentialField flying through the policy's action space, on the perceived state:
 * the map's static obstacles and the tracked moving ones, from the own-state estimate.
 */
class PotentialFieldController : public Controller {
 public:
  /** @throws geometry::ConfigError for an invalid config. */
  explicit PotentialFieldController(planning::PotentialFieldConfig config = {});
  std::string name() const override { return "potential_field"; }
  void Reset(const PerceivedState& state, const FlightContext& context, uint64_t seed) override;
  policy::Action Act(const ControlInput& input) override;
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<PotentialFieldController>(*this);
  }

 private:
  planning::PotentialField field_;
};

/**
 * planning::RrtStarTracker: plans around the map's static obstacles once per start/goal,
 * follows the path by pure pursuit from the own-state estimate, replans around the tracked
 * moving obstacles at >= 1 Hz or when blocked.
 */
class RrtStarTrackerController : public Controller {
 public:
  /**
   * The tracker on `scenario`; each Reset moves it onto the perceived map's scenario (the env's
   * current layout).
   * @throws geometry::ConfigError for a bad config or a null scenario.
   */
  RrtStarTrackerController(std::shared_ptr<const geometry::Scenario> scenario,
                           planning::RrtStarTrackerConfig config = {});
  std::string name() const override { return "rrtstar_tracker"; }
  void Reset(const PerceivedState& state, const FlightContext& context, uint64_t seed) override;
  policy::Action Act(const ControlInput& input) override;
  std::unique_ptr<Controller> Clone() const override {
    return std::make_unique<RrtStarTrackerController>(*this);
  }
  /** The tracker, e.g. for its path and counters. */
  const planning::RrtStarTracker& tracker() const { return tracker_; }

 private:
  planning::RrtStarTracker tracker_;
};

/** Names MakeBaselineController accepts. */
std::vector<std::string> BaselineControllerNames();

/**
 * Checks that `name` is one of BaselineControllerNames().
 * @throws geometry::ConfigError "<source>: <key>: unknown controller '<name>' (expected ...)".
 */
void RequireBaselineController(const std::string& name, const std::string& source,
                               const std::string& key);

/**
 * A baseline controller by name: "straight", "random", "potential_field", "rrtstar_tracker".
 * @throws geometry::ConfigError naming the value and the choices for an unknown name.
 */
std::unique_ptr<Controller> MakeBaselineController(const std::string& name,
                                                   std::shared_ptr<const geometry::Scenario> scenario,
                                                   const EnvConfig& env_config);

}  // namespace uavnav::hybrid
