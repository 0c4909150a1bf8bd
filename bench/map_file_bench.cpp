// Map files on a scale of real scans (docs/map_files.md): a synthetic outdoor OctoMap of about
// 1e5 occupied voxels at 0.2 m as a scan sees it (surfaces only: sloped terrain thinning out
// away from the sensor positions, buildings at arbitrary yaw with walls and roofs, trees with
// noisy crowns, isolated speckle), and a terrain-and-buildings triangle mesh of about 1e5
// triangles (OBJ). Written once to the temp folder (seeded; the same files every run).
//
//   BM_ScanMapLoad        Scenario::LoadFile of a scenario naming the .bt (read, check, octree,
//                         merge into boxes); counters: voxels, leaves, boxes, heap of the
//                         scenario and of a World + RayScene on it, MB
//   BM_MeshMapLoad        the same for the OBJ (assimp, chunking); counters: triangles, chunks
//   BM_ScanMapNearest3    World::NearestK(k = 3, UAV radius 0.3) at seeded points over the map
//   BM_ScanMapRays        34 rays, 15 m (RayScene::CastMany, static obstacles) at the same points
//   BM_MeshMapNearest3, BM_MeshMapRays   the same on the mesh map
#include <benchmark/benchmark.h>
#include <malloc.h>
#include <octomap/OcTree.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "uavnav/core/random.h"
#include "uavnav/geometry/map_file.h"
#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/world.h"

namespace {

using namespace uavnav;
constexpr double kPi = 3.14159265358979323846;
constexpr double kArea = 120.0;  // metres, both maps: [0, 120]² from the origin

double HeapInUseBytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd);
}

double Terrain(double x, double y) {
  return 1.5 + 1.2 * std::sin(0.045 * x) * std::cos(0.06 * y) + 0.01 * x;
}

struct Building {
  double cx, cy, yaw, sx, sy, height;
};

std::vector<Building> Buildings(core::Rng& rng) {
  std::vector<Building> out;
  for (int k = 0; k < 6; ++k) {
    Building b;
    b.cx = 15 + rng.Uniform() * 90;
    b.cy = 15 + rng.Uniform() * 90;
    b.yaw = rng.Uniform() * kPi;
    b.sx = 8 + rng.Uniform() * 10;
    b.sy = 6 + rng.Uniform() * 8;
    b.height = 6 + rng.Uniform() * 14;
    out.push_back(b);
  }
  return out;
}

// The synthetic scan as a .bt; returns its path.
const std::string& ScanMapPath() {
  static const std::string path = [] {
    const std::string p =
        (std::filesystem::temp_directory_path() / "uavnav_bench_scan.bt").string();
    core::Rng rng(2024);
    octomap::OcTree tree(0.2);
    const auto hit = [&](double x, double y, double z) { tree.updateNode(x, y, z, true, true); };
    const double sensors[3][2] = {{30, 30}, {90, 40}, {60, 95}};
    // Terrain: seen densely near a sensor, sparsely away from it.
    for (double x = 0; x < kArea; x += 0.2) {
      for (double y = 0; y < kArea; y += 0.2) {
        double near = 1e9;
        for (const auto& s : sensors) near = std::min(near, std::hypot(x - s[0], y - s[1]));
        if (rng.Uniform() > std::exp(-near / 6.0)) continue;
        hit(x, y, Terrain(x, y));
      }
    }
    // Buildings: walls and roof, at their yaw.
    for (const Building& b : Buildings(rng)) {
      const double c = std::cos(b.yaw), s = std::sin(b.yaw);
      const double base = Terrain(b.cx, b.cy);
      const auto point = [&](double u, double v, double z) {
        hit(b.cx + c * u - s * v, b.cy + s * u + c * v, base + z);
      };
      for (double z = 0; z <= b.height; z += 0.18) {
        for (double u = -b.sx / 2; u <= b.sx / 2; u += 0.15) {
          point(u, -b.sy / 2, z), point(u, b.sy / 2, z);
        }
        for (double v = -b.sy / 2; v <= b.sy / 2; v += 0.15) {
          point(-b.sx / 2, v, z), point(b.sx / 2, v, z);
        }
      }
      for (double u = -b.sx / 2; u <= b.sx / 2; u += 0.15) {
        for (double v = -b.sy / 2; v <= b.sy / 2; v += 0.15) point(u, v, b.height);
      }
    }
    // Trees: a trunk and a noisy crown (points on a jittered sphere).
    for (int k = 0; k < 30; ++k) {
      const double x = rng.Uniform() * kArea, y = rng.Uniform() * kArea;
      const double base = Terrain(x, y), crown = 2 + 2 * rng.Uniform();
      for (double z = 0; z < 4; z += 0.15) hit(x, y, base + z);
      for (int j = 0; j < 900; ++j) {
        const double th = 2 * kPi * rng.Uniform(), ph = std::acos(2 * rng.Uniform() - 1);
        const double r = crown * (0.8 + 0.4 * rng.Uniform());
        hit(x + r * std::sin(ph) * std::cos(th), y + r * std::sin(ph) * std::sin(th),
            base + 4 + crown + r * std::cos(ph));
      }
    }
    // Speckle: isolated false returns.
    for (int k = 0; k < 3000; ++k) {
      hit(rng.Uniform() * kArea, rng.Uniform() * kArea, 2 + rng.Uniform() * 25);
    }
    tree.updateInnerOccupancy();
    tree.writeBinary(p);
    return p;
  }();
  return path;
}

// A terrain grid (triangulated) with the same buildings as boxes (OBJ); returns its path.
const std::string& MeshMapPath() {
  static const std::string path = [] {
    const std::string p =
        (std::filesystem::temp_directory_path() / "uavnav_bench_mesh.obj").string();
    std::ofstream out(p);
    const int n = 220;  // (n-1)² · 2 ≈ 9.6e4 terrain triangles
    const double step = kArea / (n - 1);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        out << "v " << i * step << " " << j * step << " " << Terrain(i * step, j * step) << "\n";
    for (int i = 0; i + 1 < n; ++i)
      for (int j = 0; j + 1 < n; ++j) {
        const int a = i * n + j + 1, b = (i + 1) * n + j + 1;
        out << "f " << a << " " << b << " " << b + 1 << "\nf " << a << " " << b + 1 << " " << a + 1
            << "\n";
      }
    int base = n * n + 1;
    core::Rng rng(2024);
    for (const Building& b : Buildings(rng)) {
      const double c = std::cos(b.yaw), s = std::sin(b.yaw), z0 = Terrain(b.cx, b.cy);
      for (int k = 0; k < 8; ++k) {
        const double u = (k & 1 ? 0.5 : -0.5) * b.sx, v = (k & 2 ? 0.5 : -0.5) * b.sy;
        out << "v " << b.cx + c * u - s * v << " " << b.cy + s * u + c * v << " "
            << z0 + (k & 4 ? b.height : -1.0) << "\n";
      }
      const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                               {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
      for (const auto& q : quads) {
        out << "f " << base + q[0] << " " << base + q[1] << " " << base + q[2] << "\n"
            << "f " << base + q[0] << " " << base + q[2] << " " << base + q[3] << "\n";
      }
      base += 8;
    }
    return p;
  }();
  return path;
}

std::shared_ptr<const geometry::Scenario> MapScenario(const std::string& map_path) {
  const std::string yaml =
      "name: bench_map\nbounds: {min: [0, 0, 0], max: [120, 120, 40]}\n"
      "start: [1, 1, 38]\ngoal: [119, 119, 38]\nmaps:\n  - {file: " +
      map_path + "}\n";
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(yaml, "bench"));
}

void Load(benchmark::State& state, const std::string& path) {
  for (auto _ : state) {
    const double heap0 = HeapInUseBytes();
    const auto scenario = MapScenario(path);
    const double heap1 = HeapInUseBytes();
    const geometry::World world(scenario, 0.3);
    const geometry::RayScene rays =
        geometry::RayScene::FromWorld(world, geometry::RayTargets::kStatic);
    const double heap2 = HeapInUseBytes();
    const geometry::MapFileSummary& m = scenario->map_files()[0].summary;
    state.counters["obstacles"] = m.obstacles;
    state.counters["voxels"] = static_cast<double>(m.voxels);
    state.counters["leaves"] = static_cast<double>(m.leaves);
    state.counters["boxes"] = static_cast<double>(m.boxes);
    state.counters["triangles"] = static_cast<double>(m.triangles);
    state.counters["load_s"] = m.load_seconds;
    state.counters["scenario_heap_MB"] = (heap1 - heap0) / 1e6;
    state.counters["world_rays_heap_MB"] = (heap2 - heap1) / 1e6;
    benchmark::DoNotOptimize(rays.size());
  }
}
void BM_ScanMapLoad(benchmark::State& state) { Load(state, ScanMapPath()); }
void BM_MeshMapLoad(benchmark::State& state) { Load(state, MeshMapPath()); }
BENCHMARK(BM_ScanMapLoad)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_MeshMapLoad)->Iterations(1)->Unit(benchmark::kMillisecond);

std::vector<Eigen::Vector3d> Points() {
  core::Rng rng(5);
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < 256; ++k) {
    const double x = rng.Uniform() * kArea, y = rng.Uniform() * kArea;
    points.emplace_back(x, y, Terrain(x, y) + 1 + rng.Uniform() * 20);
  }
  return points;
}

void Nearest3(benchmark::State& state, const std::string& path) {
  const auto scenario = MapScenario(path);
  const geometry::World world(scenario, 0.3);
  const std::vector<Eigen::Vector3d> points = Points();
  geometry::ObstacleClearance out[3];
  size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(world.NearestK(points[k++ % points.size()], 3, out));
  }
}
void Rays(benchmark::State& state, const std::string& path) {
  const auto scenario = MapScenario(path);
  const geometry::World world(scenario, 0.3);
  const geometry::RayScene scene =
      geometry::RayScene::FromWorld(world, geometry::RayTargets::kStatic);
  std::vector<Eigen::Vector3d> directions;
  for (int k = 0; k < 34; ++k) {  // a Fibonacci sphere, as many rays as the observation's
    const double z = 1 - 2 * (k + 0.5) / 34, r = std::sqrt(1 - z * z), phi = k * 2.399963229728653;
    directions.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
  }
  const std::vector<Eigen::Vector3d> points = Points();
  double ranges[34];
  size_t k = 0;
  for (auto _ : state) {
    scene.CastMany(points[k++ % points.size()], directions, 15.0, ranges);
    benchmark::DoNotOptimize(ranges[0]);
  }
}
void BM_ScanMapNearest3(benchmark::State& state) { Nearest3(state, ScanMapPath()); }
void BM_ScanMapRays(benchmark::State& state) { Rays(state, ScanMapPath()); }
void BM_MeshMapNearest3(benchmark::State& state) { Nearest3(state, MeshMapPath()); }
void BM_MeshMapRays(benchmark::State& state) { Rays(state, MeshMapPath()); }
BENCHMARK(BM_ScanMapNearest3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ScanMapRays)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MeshMapNearest3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MeshMapRays)->Unit(benchmark::kMicrosecond);

}  // namespace
