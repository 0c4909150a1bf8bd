// Planner comparisons: the OMPL Benchmark log and the seeded trial summaries.
#include "uavnav/planning/planner_benchmark.h"

#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "planning_test_support.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

TEST_CASE("the OMPL benchmark log is written whole, in Planner Arena format", "[planning]") {
  const auto scene = test::SceneFromYaml(test::kPillarScene);
  OmplBenchmarkConfig bench;
  bench.time_limit_s = 0.1;
  bench.runs = 2;
  const std::string path = UAVNAV_BINARY_DIR "/planning_benchmark_test.log";
  std::remove(path.c_str());
  WriteOmplBenchmarkLog(scene, PlannerConfig{}, bench, path);
  std::ifstream in(path);
  REQUIRE(in.good());
  std::stringstream text;
  text << in.rdbuf();
  const std::string log = text.str();
  CHECK(log.find("Experiment uavnav") != std::string::npos);
  CHECK(log.find("3 planners") != std::string::npos);
  CHECK(log.find("geometric_RRTstar") != std::string::npos);
  CHECK(log.find("geometric_InformedRRTstar") != std::string::npos);
  CHECK(log.find("geometric_PRMstar") != std::string::npos);
  CHECK(log.find("2 runs") != std::string::npos);
  std::ifstream partial(path + ".partial");
  CHECK_FALSE(partial.good());
  std::remove(path.c_str());
}

TEST_CASE("benchmark inputs are checked", "[planning]") {
  const auto scene = test::SceneFromYaml(test::kPillarScene);
  OmplBenchmarkConfig bench;
  bench.planners = {PlannerType::kRrtStar, PlannerType::kBitStar};
  REQUIRE_THROWS_WITH(WriteOmplBenchmarkLog(scene, PlannerConfig{}, bench, "/tmp/unused.log"),
                      Catch::Contains("OmplBenchmarkConfig: planners[1]: bitstar crashes"));
  bench = OmplBenchmarkConfig{};
  bench.runs = 0;
  REQUIRE_THROWS_WITH(bench.Validate(), "OmplBenchmarkConfig: runs: must be >= 1, got 0");
  bench = OmplBenchmarkConfig{};
  bench.time_limit_s = 0.05;
  bench.runs = 1;
  bench.planners = {PlannerType::kRrtStar};
  REQUIRE_THROWS_WITH(
      WriteOmplBenchmarkLog(scene, PlannerConfig{}, bench, "/nonexistent-dir/x.log"),
      "/nonexistent-dir/x.log: cannot write the benchmark log");
  REQUIRE_THROWS_AS(RunPlannerTrials(scene, PlannerConfig{}, 0), geometry::ConfigError);
}

TEST_CASE("planner trials summarise the solved runs", "[planning]") {
  const auto scene = test::SceneFromYaml(test::kPillarScene);
  PlannerConfig config;
  config.time_limit_s = 0.1;
  const PlannerTrials trials = RunPlannerTrials(scene, config, 3, 5);
  REQUIRE(trials.results.size() == 3);
  CHECK(trials.solved == 3);
  std::vector<double> lengths;
  for (const PlanResult& r : trials.results) lengths.push_back(r.length_m);
  std::sort(lengths.begin(), lengths.end());
  CHECK(trials.median_length_m == lengths[1]);
  CHECK(std::isfinite(trials.median_first_solution_s));
  CHECK(Median({3.0, std::nan(""), 1.0, 2.0, 10.0}) == 2.5);
  CHECK(std::isnan(Median({})));
}

}  // namespace
}  // namespace uavnav::planning
