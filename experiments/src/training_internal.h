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
  // Most successes, then fewest collisions, then the highest return.
  bool BetterThan(const Validation& o) const {
    if (success_rate != o.success_rate) return success_rate > o.success_rate;
    if (collision_rate != o.collision_rate) return collision_rate < o.collision_rate;
    return mean_return > o.mean_return;
  }
};

/** Validates `agent` on `episodes` episodes of `env` (seeds kValidationSeed + i). */
Validation Validate(hybrid::UavNavEnv& env, policy::Agent& agent, int64_t episodes,
                    int64_t at_episode);

/** Rows of validation.csv up to `last_episode` (dropping later ones, as after a resume). */
std::vector<Validation> TruncateValidation(const std::string& path, int64_t last_episode);

/** One row of validation.csv, with its newline. */
std::string ValidationRow(const Validation& v, bool best);

}  // namespace uavnav::experiments::internal
