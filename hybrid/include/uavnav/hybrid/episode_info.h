#pragma once
/**
 * @file
 * How an episode went (DESIGN §3): outcome and per-episode statistics.
 */

#include <cstdint>
#include <limits>
#include <string>

#include "uavnav/core/enum_names.h"

namespace uavnav::hybrid {

/** The result of an episode; every finished episode has exactly one of the last three. */
enum class Outcome {
  kRunning,    ///< not finished yet
  kSuccess,    ///< goal distance < success_radius (terminated)
  kCollision,  ///< paper: clearance < safety distance; hybrid: clearance ≤ 0 (terminated)
  kTimeout,    ///< max_steps reached without success or collision (truncated)
};

/** The outcome names of outputs: "running", "success", "collision", "timeout". */
const core::EnumNames<Outcome>& OutcomeNames();
/** "running", "success", "collision", "timeout". */
std::string ToString(Outcome outcome);

/** Per-episode statistics, updated by every step. */
struct EpisodeInfo {
  /** The seed given to Reset. */
  uint64_t seed = 0;
  /** The layout flown (geometry::LayoutIndex of the seed; 0 for a fixed scenario). */
  uint64_t layout_index = 0;
  /**
   * Length of the reference path of this episode's layout, metres (filled in by Evaluate for
   * generator scenarios; 0 = unknown, then the evaluation's single reference applies).
   */
  double reference_path_length_m = 0.0;
  /** kRunning until the episode ends. */
  Outcome outcome = Outcome::kRunning;
  /** Decisions (env steps) taken; with action_repeat n each is up to n physics substeps. */
  int steps = 0;
  /** Sum of the step rewards (undiscounted). */
  double episode_return = 0.0;
  /** Length of the flown polyline, metres. */
  double path_length_m = 0.0;
  /** Simulated time, seconds (physics substeps · dt). */
  double time_s = 0.0;
  /** Smallest clearance seen, including the start state, metres (+inf with no obstacles). */
  double min_clearance_m = std::numeric_limits<double>::infinity();
  /** Whether clearance was ever below the safety distance after a physics substep. */
  bool safety_violated = false;
  /** Decisions (env steps) in which some physics substep was below the safety distance. */
  int safety_violation_steps = 0;
  /** Times the safety supervisor took over (counted by UavNavEnv::RecordSupervisedStep). */
  int supervisor_interventions = 0;
  /** Decisions in which the supervisor flew at least one substep. */
  int supervised_steps = 0;
  /** The episode's start (its layout's, on a generator scenario), metres. */
  double start[3] = {0.0, 0.0, 0.0};
  /** The episode's goal, metres. */
  double goal[3] = {0.0, 0.0, 0.0};
  /** Where the UAV is after the last step (or Reset), metres. */
  double final_position[3] = {0.0, 0.0, 0.0};
  /** Distance from the UAV centre to the goal after the last step, metres. */
  double final_goal_distance_m = 0.0;
};

/** Header of the per-episode CSV (bench's episodes.csv, eval --episodes-csv), with newline. */
std::string EpisodeCsvHeader();
/** One CSV row for `info` of method `method`, with newline. */
std::string EpisodeCsvRow(const std::string& method, const EpisodeInfo& info);

}  // namespace uavnav::hybrid
