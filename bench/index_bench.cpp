// The spatial index's own measurements (issue 33, docs/speed.md "Large maps"):
//
//   BM_WorldNearestK/n/moving/index   World::NearestK (k = 3) at points along a mission, time
//                                     advancing 0.1 s a query, on random maps of n obstacles
//                                     (a fifth moving) at paper_test's density; moving:1 asks
//                                     for the moving list too (as the navigator's env does).
//                                     Where the index starts to pay (World::kIndexMinObstacles).
//   BM_StaticMinClearance/index       World::MinStaticClearance over 5000 static obstacles
//   BM_FclBroadphaseMinClearance      the same minimum from FCL's DynamicAABBTree broadphase
//                                     (fcl::DynamicAABBTreeCollisionManager::distance with
//                                     FCL's default distance callback): the library the
//                                     project would otherwise use, measured against ours.
#include <benchmark/benchmark.h>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/broadphase/default_broadphase_callbacks.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

#include <cmath>
#include <memory>
#include <vector>

#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/random_map.h"
#include "uavnav/geometry/world.h"

namespace {

using namespace uavnav;

std::shared_ptr<const geometry::Scenario> Map(int n, double side) {
  geometry::RandomMapSpec spec;
  spec.num_static = n - n / 5;
  spec.num_moving = n / 5;
  spec.side_m = side;
  spec.mission_m = 0.8 * side;
  spec.seed = 35;
  return geometry::RandomMapScenario(spec);
}

// A point of the mission line of `scenario`, query k of 500.
Eigen::Vector3d MissionPoint(const geometry::Scenario& scenario, int k) {
  const double s = (k % 500) / 500.0;
  return scenario.start() + s * (scenario.goal() - scenario.start());
}

void BM_WorldNearestK(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  // paper_test's density: 12 obstacles over 60 m × 60 m (the generator's floor is 40 m high).
  const auto scenario = Map(n, std::max(60.0, 60.0 * std::sqrt(n / 12.0)));
  geometry::World world(scenario, 0.3);
  world.SetEpisode(geometry::SampleEpisode(*scenario, 1));
  world.set_indexed(state.range(2) != 0);
  const bool moving = state.range(1) != 0;
  geometry::ObstacleClearance all[3], near_moving[3];
  int num_all = 0, num_moving = 0, k = 0;
  for (auto _ : state) {
    world.SetTime(0.1 * k);
    const Eigen::Vector3d p = MissionPoint(*scenario, k++);
    if (moving) {
      world.NearestK(p, 3, all, &num_all, near_moving, &num_moving);
    } else {
      num_all = world.NearestK(p, 3, all);
    }
    benchmark::DoNotOptimize(all[0].distance_m);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_WorldNearestK)
    ->ArgsProduct({{8, 12, 16, 24, 32, 48, 64, 128, 512, 4096}, {0, 1}, {0, 1}})
    ->ArgNames({"n", "moving", "index"});

// 5000 static obstacles over 1.4 km, queried along the mission.
std::shared_ptr<const geometry::Scenario> StaticTown() {
  static const auto town = [] {
    geometry::RandomMapSpec spec;
    spec.num_static = 5000;
    spec.num_moving = 0;
    spec.seed = 36;
    return geometry::RandomMapScenario(spec);
  }();
  return town;
}

void BM_StaticMinClearance(benchmark::State& state) {
  const auto scenario = StaticTown();
  geometry::World world(scenario, 0.3);
  world.set_indexed(state.range(0) != 0);
  int k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(world.MinStaticClearance(MissionPoint(*scenario, k++)));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StaticMinClearance)->Arg(0)->Arg(1)->ArgName("index");

void BM_FclBroadphaseMinClearance(benchmark::State& state) {
  const auto scenario = StaticTown();
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;
  std::vector<fcl::CollisionObjectd*> pointers;
  for (const geometry::Obstacle& o : scenario->obstacles()) {
    std::shared_ptr<fcl::CollisionGeometryd> shape;
    if (o.shape.type == geometry::ShapeType::kSphere) {
      shape = std::make_shared<fcl::Sphered>(o.shape.radius_m);
    } else if (o.shape.type == geometry::ShapeType::kBox) {
      shape = std::make_shared<fcl::Boxd>(o.shape.box_size_m);
    } else {
      shape = std::make_shared<fcl::Cylinderd>(o.shape.radius_m, o.shape.height_m);
    }
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.linear() = o.rotation;
    pose.translation() = o.trajectory.Position(0.0);
    objects.push_back(std::make_unique<fcl::CollisionObjectd>(shape, pose));
    objects.back()->computeAABB();
    pointers.push_back(objects.back().get());
  }
  fcl::DynamicAABBTreeCollisionManagerd manager;
  manager.registerObjects(pointers);
  manager.setup();
  fcl::CollisionObjectd uav(std::make_shared<fcl::Sphered>(0.3));
  int k = 0;
  for (auto _ : state) {
    uav.setTranslation(MissionPoint(*scenario, k++));
    uav.computeAABB();
    fcl::DefaultDistanceData<double> data;
    data.request.enable_nearest_points = true;
    manager.distance(&uav, &data, fcl::DefaultDistanceFunction);
    benchmark::DoNotOptimize(data.result.min_distance);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_FclBroadphaseMinClearance);

}  // namespace
