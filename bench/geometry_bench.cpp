// World clearance queries vs the same pairs as a plain loop of fcl::distance (DESIGN §8:
// ratio <= 1.3). Both use the test scenario with all 12 obstacles of an episode active.
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>

#include "uavnav/geometry/world.h"

namespace {

using uavnav::geometry::Scenario;
using uavnav::geometry::World;

std::shared_ptr<const Scenario> TestScenario() {
  static const auto scenario = std::make_shared<const Scenario>(
      Scenario::LoadFile(UAVNAV_SOURCE_DIR "/configs/scenarios/paper_test.yaml"));
  return scenario;
}

// A UAV path along the start-goal line; time advances 0.1 s per query, as in an episode.
Eigen::Vector3d PathPoint(int k) {
  const double s = (k % 500) / 500.0;
  return Eigen::Vector3d(10 + 40 * s, 10 + 40 * s, 5 + 5 * s);
}

void BM_WorldClearance(benchmark::State& state) {
  const auto scenario = TestScenario();
  World world(scenario, 0.3);
  world.SetEpisode(uavnav::geometry::SampleEpisode(*scenario, 1));
  std::vector<uavnav::geometry::ObstacleClearance> out;
  int k = 0;
  for (auto _ : state) {
    world.SetTime(0.1 * k);
    world.Clearances(PathPoint(k), &out);
    benchmark::DoNotOptimize(out.data());
    ++k;
  }
  state.counters["obstacles"] = static_cast<double>(world.active().size());
  state.SetItemsProcessed(state.iterations() * world.active().size());
}
BENCHMARK(BM_WorldClearance);

// The same pairs: FCL geometries posed at the same trajectory positions, one fcl::distance each.
void BM_RawFclClearance(benchmark::State& state) {
  const auto scenario = TestScenario();
  World world(scenario, 0.3);  // used only for the active set and trajectories
  world.SetEpisode(uavnav::geometry::SampleEpisode(*scenario, 1));
  std::vector<std::shared_ptr<fcl::CollisionGeometryd>> geometries;
  std::vector<int> ids = world.active();
  for (int i : ids) {
    const auto& shape = scenario->obstacles()[i].shape;
    switch (shape.type) {
      case uavnav::geometry::ShapeType::kSphere:
        geometries.push_back(std::make_shared<fcl::Sphered>(shape.radius_m));
        break;
      case uavnav::geometry::ShapeType::kBox:
        geometries.push_back(std::make_shared<fcl::Boxd>(shape.box_size_m));
        break;
      case uavnav::geometry::ShapeType::kCylinder:
        geometries.push_back(std::make_shared<fcl::Cylinderd>(shape.radius_m, shape.height_m));
        break;
    }
  }
  const fcl::Sphered uav(0.3);
  fcl::DistanceRequestd request;
  request.enable_nearest_points = true;
  std::vector<fcl::Transform3d> poses(ids.size(), fcl::Transform3d::Identity());
  int k = 0;
  for (auto _ : state) {
    const double t = 0.1 * k;
    for (size_t n = 0; n < ids.size(); ++n) {
      poses[n].linear() = scenario->obstacles()[ids[n]].rotation;
      poses[n].translation() = world.trajectory(ids[n]).Position(t);
    }
    fcl::Transform3d uav_pose = fcl::Transform3d::Identity();
    uav_pose.translation() = PathPoint(k);
    for (size_t n = 0; n < ids.size(); ++n) {
      fcl::DistanceResultd result;
      fcl::distance(geometries[n].get(), poses[n], &uav, uav_pose, request, result);
      benchmark::DoNotOptimize(result.min_distance);
    }
    ++k;
  }
  state.counters["obstacles"] = static_cast<double>(ids.size());
  state.SetItemsProcessed(state.iterations() * ids.size());
}
BENCHMARK(BM_RawFclClearance);

}  // namespace
