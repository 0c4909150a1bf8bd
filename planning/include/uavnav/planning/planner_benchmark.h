#pragma once
/**
 * @file
 * Planner comparisons: OMPL Benchmark logs (Planner Arena) and seeded trial summaries.
 */

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/geometry/scenario.h"
#include "uavnav/planning/planner_config.h"
#include "uavnav/planning/reference_planner.h"

namespace uavnav::planning {

/** What WriteOmplBenchmarkLog runs. */
struct OmplBenchmarkConfig {
  /**
   * Planners to compare. BIT* is refused: it crashes ompl::tools::Benchmark in OMPL 1.5.2
   * (NOTES.md; fixed upstream later). Benchmark it through RunPlannerTrials instead.
   */
  std::vector<PlannerType> planners = {PlannerType::kRrtStar, PlannerType::kInformedRrtStar,
                                       PlannerType::kPrmStar};
  /** Time per run, seconds (> 0). */
  double time_limit_s = 1.0;
  /** Runs per planner (>= 1). */
  int runs = 10;
  /** Memory limit per run, MB (> 0). */
  double memory_limit_mb = 4096.0;
  /** Experiment name recorded in the log. */
  std::string experiment_name = "uavnav";

  /** @throws geometry::ConfigError("OmplBenchmarkConfig", field, ...) for a bad field. */
  void Validate() const;
};

/**
 * Runs ompl::tools::Benchmark on the scenario's start-goal query around its static obstacles,
 * with the validity rules of ReferencePlanner (`base` gives safety distance, UAV radius,
 * resolution, range and goal bias; its planner and time limit are replaced by `bench`'s), and
 * writes the log (the Planner Arena / ompl_benchmark_statistics.py format) to `log_path`: first
 * to a temporary file, renamed when complete, so no partial log is left behind. The validity
 * checker reports real clearance, so the log's clearance columns are in metres. Runs use OMPL's
 * process-global seed (recorded in the log; see SeedOmplGlobalRng).
 * @throws geometry::ConfigError for a bad config, an invalid start or goal, or an unwritable
 * log_path.
 */
void WriteOmplBenchmarkLog(std::shared_ptr<const geometry::Scenario> scenario,
                           const PlannerConfig& base, const OmplBenchmarkConfig& bench,
                           const std::string& log_path);

/** Results of one planner configuration over several seeds. */
struct PlannerTrials {
  /** The configuration as given (each run replaces its seed). */
  PlannerConfig config;
  /** One result per seed, in seed order. */
  std::vector<PlanResult> results;
  /** Seeds with status kSolved. */
  int solved = 0;
  /** Medians over the solved runs (NaN when none solved). */
  double median_length_m = 0.0;
  /** Median PlanResult::first_solution_time_s over the solved runs, seconds. */
  double median_first_solution_s = 0.0;
  /** Median PlanResult::planning_time_s over the solved runs, seconds. */
  double median_planning_time_s = 0.0;
};

/**
 * Plans the scenario's start-goal query once per seed (first_seed, first_seed + 1, ...) with
 * `config` (its seed replaced) and summarises the solved runs.
 * @throws geometry::ConfigError for a bad config or num_seeds < 1.
 */
PlannerTrials RunPlannerTrials(std::shared_ptr<const geometry::Scenario> scenario,
                               const PlannerConfig& config, int num_seeds, uint32_t first_seed = 1);

/** Median of the finite values (NaN when there are none). */
double Median(std::vector<double> values);

}  // namespace uavnav::planning
