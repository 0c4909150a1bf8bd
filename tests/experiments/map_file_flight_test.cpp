// Missions flown inside maps loaded from files (docs/map_files.md): an OctoMap "town" (blocks
// and a wall with a gap, written with the octomap API, turned 30°) and a mesh of pillars (an
// OBJ written here, turned and scaled). A layout generator draws missions in each; the drawn
// endpoints keep their clearance from the map (checked against the voxels / boxes by brute
// force), and the RRT* tracker and the shipped navigator, both with the supervisor, fly them
// through the existing eval path without a collision.
#include <octomap/OcTree.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "test_files.h"
#include "uavnav/experiments/eval_run.h"
#include "uavnav/experiments/recording.h"
#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/triangle_mesh.h"
#include "uavnav/planning/layout_path_check.h"

namespace uavnav::experiments {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Block {
  Eigen::Vector3d lo, hi;  // the map file's frame, metres
};

// The town: four blocks and a wall across the middle with a gap (file frame).
const std::vector<Block> kTown = {{{-20, -20, 0}, {-12, -12, 18}}, {{10, -22, 0}, {18, -14, 12}},
                                  {{-22, 12, 0}, {-14, 20, 15}},   {{12, 10, 0}, {20, 18, 20}},
                                  {{-25, -1, 0}, {-3, 1, 10}},     {{3, -1, 0}, {25, 1, 10}}};
constexpr double kTownRes = 0.5;
const Eigen::Vector3d kTownPosition(40, 40, 0);
constexpr double kTownYawDeg = 30;

void WriteTown(const std::string& path) {
  octomap::OcTree tree(kTownRes);
  for (const Block& b : kTown) {
    for (double x = b.lo.x() + kTownRes / 2; x < b.hi.x(); x += kTownRes)
      for (double y = b.lo.y() + kTownRes / 2; y < b.hi.y(); y += kTownRes)
        for (double z = b.lo.z() + kTownRes / 2; z < b.hi.z(); z += kTownRes)
          tree.updateNode(octomap::point3d(x, y, z), true);
  }
  tree.updateInnerOccupancy();
  REQUIRE(tree.writeBinary(path));
}

// Pillars as one OBJ: boxes [lo, hi] (file frame), 12 triangles each; 2 m square, 9 m apart.
const std::vector<Block> kPillars = {
    {{-9.5, -9.5, 0}, {-7.5, -7.5, 25}}, {{-1, -11, 0}, {1, -9, 25}},
    {{8.5, -8.5, 0}, {10.5, -6.5, 25}},  {{-10, 0.5, 0}, {-8, 2.5, 25}},
    {{-0.5, -0.5, 0}, {1.5, 1.5, 25}},   {{7.5, 1.5, 0}, {9.5, 3.5, 25}},
    {{-8.5, 8.5, 0}, {-6.5, 10.5, 25}},  {{0.5, 8.5, 0}, {2.5, 10.5, 25}},
    {{9.5, 9.5, 0}, {11.5, 11.5, 25}}};
const Eigen::Vector3d kPillarsPosition(30, 30, 0);
constexpr double kPillarsYawDeg = 20;
constexpr double kPillarsScale = 1.5;

void WritePillars(const std::string& path) {
  std::ofstream out(path);
  int base = 1;
  for (const Block& b : kPillars) {
    for (int k = 0; k < 8; ++k) {
      out << "v " << ((k & 1) ? b.hi.x() : b.lo.x()) << " " << ((k & 2) ? b.hi.y() : b.lo.y())
          << " " << ((k & 4) ? b.hi.z() : b.lo.z()) << "\n";
    }
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                             {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
      out << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << "\n";
      out << "f " << base + q[0] << " " << base + q[2] << " " << base + q[3] << "\n";
    }
    base += 8;
  }
}

// Signed distance from p (world) to the blocks placed by (position, yaw, scale): the truth the
// endpoints are checked against, independent of the loaders.
double BlocksDistance(const std::vector<Block>& blocks, const Eigen::Vector3d& position,
                      double yaw_deg, double scale, const Eigen::Vector3d& p) {
  const double c = std::cos(yaw_deg * kPi / 180), s = std::sin(yaw_deg * kPi / 180);
  const Eigen::Vector3d d = p - position;
  const Eigen::Vector3d q =
      Eigen::Vector3d(c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()) / scale;
  double best = kInf;
  for (const Block& b : blocks) {
    const Eigen::Vector3d center = 0.5 * (b.lo + b.hi), half = 0.5 * (b.hi - b.lo);
    const Eigen::Vector3d e = (q - center).cwiseAbs() - half;
    best = std::min(best, scale * (e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0)));
  }
  return best;
}

std::string MissionScenario(const std::string& name, const std::string& map_entry) {
  return "name: " + name +
         "\n"
         "bounds: {min: [0, 0, 0], max: [80, 80, 30]}\n"
         "min_altitude: 0.5\n"
         "start: [2, 2, 2]\ngoal: [78, 78, 2]\n"
         "maps:\n  - " +
         map_entry +
         "\n"
         "layout:\n"
         "  seed: 5\n"
         "  episodes_per_layout: 1\n"
         "  max_attempts: 300\n"
         "  mission: {distance: [30, 60], altitude: [3, 12], margin: 4}\n"
         "  corridor: {along: [0.2, 0.8], half_width: 4, vertical: [-1, 1]}\n"
         "  static: {}\n"
         "  dynamic: {count: 0, shapes: {sphere: {weight: 1, radius: [1, 1.5]}},\n"
         "            trajectories: {circular: {speed: [0.4, 1.0], radius: [2, 3], planes: "
         "[xy]}}}\n"
         "  constraints:\n"
         "    cutting_static: 0\n"
         "    endpoint_clearance: 4.0\n"
         "    safety_distance: 2.0\n"
         "    uav_radius: 0.3\n"
         "    path_check: true\n"
         "    descent: true\n";
}

void FlyMissions(const std::string& scenario_path, const std::vector<Block>& blocks,
                 const Eigen::Vector3d& position, double yaw_deg, double scale) {
  const geometry::Scenario generator = geometry::Scenario::LoadFile(scenario_path);
  REQUIRE(generator.map_files().size() == 1);
  constexpr int kEpisodes = 4;
  constexpr uint64_t kSeed = 1000000;
  // The generator's missions keep endpoint_clearance from the map (the blocks' true surface).
  for (int k = 0; k < kEpisodes; ++k) {
    const geometry::EpisodeSample sample =
        geometry::SampleEpisode(generator, kSeed + k, planning::MakeLayoutPathCheck());
    REQUIRE(sample.layout);
    for (const Eigen::Vector3d& p : {sample.layout->start(), sample.layout->goal()}) {
      const double d = BlocksDistance(blocks, position, yaw_deg, scale, p);
      INFO("episode " << kSeed + k << " endpoint " << p.transpose() << " at " << d << " m");
      CHECK(d >= 4.0 - 1e-9);
    }
  }
  for (const bool navigator : {false, true}) {
    EvalOptions options;
    if (navigator) {
      options.checkpoint = UAVNAV_SOURCE_DIR "/models/navigator_sac.ckpt";
    } else {
      options.controller = "rrtstar_tracker";
    }
    options.scenario = scenario_path;
    options.supervisor = true;
    options.episodes = kEpisodes;
    options.seed = kSeed;
    options.threads = 2;
    options.reference = false;
    const EvalRun run = RunEval(MakeEvalRequest(options, "test"));
    int success = 0;
    for (const hybrid::EpisodeInfo& e : run.result.episodes) {
      INFO(run.name << " episode " << e.seed << ": " << ToString(e.outcome) << ", min clearance "
                    << e.min_clearance_m);
      CHECK(e.outcome != hybrid::Outcome::kCollision);
      CHECK(e.min_clearance_m > 0);
      success += e.outcome == hybrid::Outcome::kSuccess;
    }
    WARN(scenario_path << ": " << run.name << " " << success << "/" << kEpisodes
                       << " successes, collision rate " << run.result.metrics.collision_rate);
    // The outcomes that matter here are collisions; the tracker also reaches most goals.
    if (!navigator) CHECK(success >= kEpisodes / 2);
  }
}

TEST_CASE("Missions inside an OctoMap are drawn clear of it and flown without a collision",
          "[map_files][evaluation]") {
  const std::string dir = testing::TempDir("map_flight_octomap");
  WriteTown(dir + "/town.bt");
  const std::string path = dir + "/town.yaml";
  std::ofstream(path) << MissionScenario(
      "town", "{file: town.bt, name: town, position: [40, 40, 0], yaw: 30}");
  FlyMissions(path, kTown, kTownPosition, kTownYawDeg, 1.0);
}

TEST_CASE("Missions inside a mesh map are drawn clear of it and flown without a collision",
          "[map_files][evaluation]") {
  const std::string dir = testing::TempDir("map_flight_mesh");
  WritePillars(dir + "/pillars.obj");
  const std::string path = dir + "/pillars.yaml";
  std::ofstream(path) << MissionScenario(
      "pillars",
      "{file: pillars.obj, name: pillars, position: [30, 30, 0], yaw: 20, scale: 1.5, "
      "max_triangles_per_chunk: 24}");
  FlyMissions(path, kPillars, kPillarsPosition, kPillarsYawDeg, kPillarsScale);
}

TEST_CASE("A recording of a scenario with map files keeps its voxel and mesh chunks",
          "[map_files][recording]") {
  const std::string dir = testing::TempDir("map_recording");
  EvalOptions options;
  options.controller = "straight";
  options.scenario = UAVNAV_SOURCE_DIR "/configs/scenarios/map_files_example.yaml";
  options.episodes = 1;
  options.threads = 1;
  options.reference = false;
  options.record = dir + "/maps.json";
  RunEval(MakeEvalRequest(options, "test"));
  const Recording rec = LoadRecording(dir + "/maps.json");
  const geometry::Scenario scenario = geometry::Scenario::LoadFile(options.scenario);
  REQUIRE(rec.scenario.obstacles.size() == scenario.obstacles().size());
  int voxels = 0, meshes = 0;
  for (size_t i = 0; i < rec.scenario.obstacles.size(); ++i) {
    const geometry::Shape& got = rec.scenario.obstacles[i].shape;
    const geometry::Shape& want = scenario.obstacles()[i].shape;
    REQUIRE(got.type == want.type);
    if (want.type == geometry::ShapeType::kBoxSet) {
      ++voxels;
      REQUIRE(got.boxes->centers.size() == want.boxes->centers.size());
      for (size_t k = 0; k < want.boxes->centers.size(); ++k) {  // millimetres
        CHECK((got.boxes->centers[k] - want.boxes->centers[k]).cwiseAbs().maxCoeff() <= 5e-4);
        CHECK((got.boxes->halves[k] - want.boxes->halves[k]).cwiseAbs().maxCoeff() <= 5e-4);
      }
    }
    if (want.type == geometry::ShapeType::kMesh) {
      ++meshes;
      CHECK(got.mesh->triangles == want.mesh->triangles);
      REQUIRE(got.mesh->vertices.size() == want.mesh->vertices.size());
      for (size_t k = 0; k < want.mesh->vertices.size(); ++k) {
        CHECK((got.mesh->vertices[k] - want.mesh->vertices[k]).cwiseAbs().maxCoeff() <= 5e-4);
      }
    }
  }
  CHECK(voxels == 1);
  CHECK(meshes == 1);
}

}  // namespace
}  // namespace uavnav::experiments
