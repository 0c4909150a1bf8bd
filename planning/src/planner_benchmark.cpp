#include "uavnav/planning/planner_benchmark.h"

#include <ompl/geometric/SimpleSetup.h>
#include <ompl/tools/benchmark/Benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

#include "ompl_problem.h"
#include "uavnav/core/atomic_file.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {

namespace ob = ompl::base;
namespace og = ompl::geometric;

void OmplBenchmarkConfig::Validate() const {
  auto fail = [](const std::string& key, const std::string& what) {
    throw geometry::ConfigError("OmplBenchmarkConfig", key, what);
  };
  if (planners.empty()) fail("planners", "must not be empty");
  for (size_t i = 0; i < planners.size(); ++i) {
    if (planners[i] == PlannerType::kBitStar) {
      fail("planners[" + std::to_string(i) + "]",
           "bitstar crashes ompl::tools::Benchmark in OMPL 1.5.2; use rrtstar, "
           "informed_rrtstar or prmstar");
    }
  }
  std::ostringstream got;
  if (!(std::isfinite(time_limit_s) && time_limit_s > 0)) {
    got << "must be > 0, got " << time_limit_s;
    fail("time_limit_s", got.str());
  }
  if (runs < 1) fail("runs", "must be >= 1, got " + std::to_string(runs));
  if (!(std::isfinite(memory_limit_mb) && memory_limit_mb > 0)) {
    got << "must be > 0, got " << memory_limit_mb;
    fail("memory_limit_mb", got.str());
  }
}

void WriteOmplBenchmarkLog(std::shared_ptr<const geometry::Scenario> scenario,
                           const PlannerConfig& base, const OmplBenchmarkConfig& bench,
                           const std::string& log_path) {
  if (!scenario)
    throw geometry::ConfigError("WriteOmplBenchmarkLog", "scenario", "must not be null");
  base.Validate();
  bench.Validate();
  // The same bounds and validity rules as ReferencePlanner (a planner also gives the checks).
  const ReferencePlanner reference(scenario, base);
  for (const auto& [key, point] : {std::make_pair(std::string("start"), scenario->start()),
                                   std::make_pair(std::string("goal"), scenario->goal())}) {
    if (!reference.IsValid(point)) {
      throw geometry::ConfigError(scenario->source(), key,
                                  "closer than the safety distance to an obstacle, or out of the "
                                  "planning bounds: nothing to benchmark");
    }
  }
  // Fail before a long run, not after it, when the log cannot be written.
  const std::string temporary = log_path + ".partial";
  if (!std::ofstream(temporary).good()) {
    throw geometry::ConfigError(log_path, "", "cannot write the benchmark log");
  }
  const geometry::World world(scenario, base.uav_radius_m);
  const ClearanceField field(&world, base.uav_radius_m, nullptr, nullptr);
  Eigen::Vector3d low = scenario->bounds_min(), high = scenario->bounds_max();
  low.z() = std::max(low.z(), scenario->min_altitude());
  if (base.monotone_altitude) {
    low.z() = std::max(low.z(), scenario->start().z());
    high.z() = std::max(low.z(), std::min(high.z(), scenario->goal().z()));
  }
  const internal::OmplProblem problem =
      internal::MakeOmplProblem(base, low, high, &field, base.safety_distance_m + kValidityMarginM,
                                scenario->start(), scenario->goal(), base.seed);
  og::SimpleSetup setup(problem.si);
  ob::ScopedState<> start(problem.si->getStateSpace()), goal(problem.si->getStateSpace());
  for (int i = 0; i < 3; ++i) {
    start[i] = scenario->start()[i];
    goal[i] = scenario->goal()[i];
  }
  setup.setStartAndGoalStates(start, goal);
  setup.setOptimizationObjective(problem.pdef->getOptimizationObjective());

  ompl::tools::Benchmark benchmark(setup, bench.experiment_name);
  uint32_t planner_index = 0;
  for (PlannerType type : bench.planners) {
    PlannerConfig config = base;
    config.planner = type;
    const uint32_t seed = internal::OmplSeed(base.seed, 10 + planner_index++);
    benchmark.addPlannerAllocator([config, seed](const ob::SpaceInformationPtr& si) {
      return internal::MakePlanner(config, si, seed);
    });
  }
  ompl::tools::Benchmark::Request request(bench.time_limit_s, bench.memory_limit_mb,
                                          static_cast<unsigned>(bench.runs),
                                          /*timeBetweenUpdates=*/0.05, /*displayProgress=*/false,
                                          /*saveConsoleOutput=*/false, /*simplify=*/true);
  benchmark.benchmark(request);

  bool written = benchmark.saveResultsToFile(temporary.c_str());
  if (written) {
    try {
      core::CommitTemporaryFile(temporary, log_path);
    } catch (const core::ConfigError&) {
      written = false;
    }
  }
  if (!written) {
    std::remove(temporary.c_str());
    throw geometry::ConfigError(log_path, "", "cannot write the benchmark log");
  }
}

double Median(std::vector<double> values) {
  values.erase(
      std::remove_if(values.begin(), values.end(), [](double v) { return !std::isfinite(v); }),
      values.end());
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

PlannerTrials RunPlannerTrials(std::shared_ptr<const geometry::Scenario> scenario,
                               const PlannerConfig& config, int num_seeds, uint32_t first_seed) {
  if (num_seeds < 1) {
    throw geometry::ConfigError("RunPlannerTrials", "num_seeds",
                                "must be >= 1, got " + std::to_string(num_seeds));
  }
  PlannerTrials trials;
  trials.config = config;
  std::vector<double> lengths, first, total;
  for (int k = 0; k < num_seeds; ++k) {
    PlannerConfig seeded = config;
    seeded.seed = first_seed + static_cast<uint32_t>(k);
    PlanResult result = ReferencePlanner(scenario, seeded).Plan();
    if (result.solved()) {
      ++trials.solved;
      lengths.push_back(result.length_m);
      first.push_back(result.first_solution_time_s);
      total.push_back(result.planning_time_s);
    }
    trials.results.push_back(std::move(result));
  }
  trials.median_length_m = Median(lengths);
  trials.median_first_solution_s = Median(first);
  trials.median_planning_time_s = Median(total);
  return trials;
}

}  // namespace uavnav::planning
