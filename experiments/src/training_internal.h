#pragma once
// Internal: the pieces of Train() that live in their own files (training_log.cpp, the CSV log;
// training_validation.cpp, the validation rollouts). Not installed.

#include <cstdint>
#include <string>
#include <vector>

#include "uavnav/hybrid/uav_nav_env.h"
#include "uavnav/policy/agent.h"

namespace uavnav::experiments::internal {

/** The header of train_log.csv (DESIGN §7's columns). */
extern const char* const kTrainingLogHeader;
/** The header of validation.csv. */
extern const char* const kValidationHeader;

/**
 * Keeps the first `rows` data rows of the training log (dropping episodes after the
 * checkpoint), rewritten atomically, and returns them.
 */
std::vector<std::string> TruncateLog(const std::string& path, int64_t rows);

/**
 * Appends `text` to the file at `path` and flushes it.
 * @throws core::ConfigError "<path>: cannot append to the file" when the write fails.
 */
void AppendToFile(const std::string& path, const std::string& text);

/** One validation of the current policy: deterministic actions on seeded episodes. */
struct Validation {
  int64_t episode = 0;
  double success_rate = 0, collision_rate = 0, timeout_rate = 0, mean_return = 0;
  double mean_final_goal_distance = 0;
  /** Episodes that came within the safety distance of an obstacle. */
  double safety_violation_rate = 0;
  // With violation_weight w > 0 the highest success − collisions − w · violations first;
  // then most successes, fewest collisions, the highest return.
  bool BetterThan(const Validation& o, double violation_weight = 0.0) const {
    if (violation_weight > 0) {
      const double score = success_rate - collision_rate - violation_weight * safety_violation_rate;
      const double other =
          o.success_rate - o.collision_rate - violation_weight * o.safety_violation_rate;
      if (score != other) return score > other;
    }
    if (success_rate != o.success_rate) return success_rate > o.success_rate;
    if (collision_rate != o.collision_rate) return collision_rate < o.collision_rate;
    return mean_return > o.mean_return;
  }
};

class TrainingEnv;

/**
 * Validates `agent` on each component of `env`: its `episodes[k]` episodes (seeds
 * kValidationSeed + i), pooled over the components.
 */
Validation Validate(TrainingEnv& env, policy::Agent& agent, const std::vector<int64_t>& episodes,
                    int64_t at_episode);

/** Rows of validation.csv up to `last_episode` (dropping later ones, as after a resume). */
std::vector<Validation> TruncateValidation(const std::string& path, int64_t last_episode);

/** One row of validation.csv, with its newline. */
std::string ValidationRow(const Validation& v, bool best);

}  // namespace uavnav::experiments::internal
