// Map files (docs/map_files.md) against independent truths: an OctoMap of a voxelized ball
// written with the octomap API (clearance and rays against the exact union of its voxels, by
// brute force over every voxel, and against the ball within the resolution), meshes of a cube
// and a tetrahedron written as OBJ / STL / PLY text (clearance against the box's closed form and
// against point-triangle distances computed another way, rays against the slab method), the
// voxel merge's cover, and the one-line errors for missing, truncated and malformed files.
#include "uavnav/geometry/map_file.h"

#include <octomap/OcTree.h>

#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "test_files.h"
#include "test_support.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using test::Rng;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kPi = 3.14159265358979323846;

void WriteText(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}
std::string ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::shared_ptr<const Scenario> Load(const std::string& yaml, const std::string& dir) {
  const std::string path = dir + "/scenario.yaml";
  WriteText(path, yaml);
  return std::make_shared<const Scenario>(Scenario::LoadFile(path));
}

// The minimum over a World's static obstacles, exhaustively (no index, no culling).
double ExhaustiveClearance(const World& world, const Eigen::Vector3d& p) {
  double best = kInf;
  for (int i = 0; i < world.scenario().num_static(); ++i) {
    best = std::min(best, world.ClearanceTo(i, p).distance_m);
  }
  return best;
}

// ---- OctoMap: a ball of voxels ---------------------------------------------------------

constexpr double kRes = 0.25;
const Eigen::Vector3d kBallCenterFile(1.0, -2.0, 3.0);  // in the file's frame
constexpr double kBallRadius = 2.6;

// Writes the ball's voxels (every cell whose centre lies inside it) as .bt and .ot; returns
// the cell centres (file frame).
std::vector<Eigen::Vector3d> WriteBall(const std::string& bt, const std::string& ot) {
  octomap::OcTree tree(kRes);
  std::vector<Eigen::Vector3d> centres;
  const int n = static_cast<int>(std::ceil(kBallRadius / kRes)) + 1;
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      for (int k = -n; k <= n; ++k) {
        // Cell centres on the octomap grid: (m + 0.5) · res.
        const Eigen::Vector3d c((std::floor(kBallCenterFile.x() / kRes) + i + 0.5) * kRes,
                                (std::floor(kBallCenterFile.y() / kRes) + j + 0.5) * kRes,
                                (std::floor(kBallCenterFile.z() / kRes) + k + 0.5) * kRes);
        if ((c - kBallCenterFile).norm() > kBallRadius) continue;
        tree.updateNode(octomap::point3d(c.x(), c.y(), c.z()), true);
        centres.push_back(c);
      }
    }
  }
  // One free observation outside: free leaves must not become obstacles.
  tree.updateNode(octomap::point3d(10.1, 10.1, 10.1), false);
  tree.updateInnerOccupancy();
  REQUIRE(tree.writeBinary(bt));
  REQUIRE(tree.write(ot));
  return centres;
}

// The exact signed distance to the union of the voxels (world frame), by brute force: outside
// the union it is the smallest box distance (what the merged boxes must give, exactly).
double VoxelUnionDistance(const std::vector<Eigen::Vector3d>& world_centres,
                          const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half,
                          const Eigen::Vector3d& p) {
  double best = kInf;
  for (const Eigen::Vector3d& c : world_centres) {
    best = std::min(best, test::SdfBox(rotation.transpose() * (p - c), half));
  }
  return best;
}

// The first hit of a ray on the voxels by the slab method, brute force over all of them.
double VoxelUnionRay(const std::vector<Eigen::Vector3d>& world_centres,
                     const Eigen::Matrix3d& rotation, const Eigen::Vector3d& half,
                     const Eigen::Vector3d& o, const Eigen::Vector3d& d, double range) {
  double best = range;
  for (const Eigen::Vector3d& c : world_centres) {
    const Eigen::Vector3d q = rotation.transpose() * (o - c);
    const Eigen::Vector3d e = rotation.transpose() * d;
    double lo = -kInf, hi = kInf;
    bool miss = false;
    for (int a = 0; a < 3; ++a) {
      if (e[a] == 0) {
        if (std::abs(q[a]) > half[a]) miss = true;
        continue;
      }
      double t1 = (-half[a] - q[a]) / e[a], t2 = (half[a] - q[a]) / e[a];
      if (t1 > t2) std::swap(t1, t2);
      lo = std::max(lo, t1);
      hi = std::min(hi, t2);
    }
    if (miss || lo > hi || hi < 0) continue;
    best = std::min(best, std::max(lo, 0.0));
  }
  return best;
}

TEST_CASE("An OctoMap's voxels: clearance exact to their union, within the resolution of the ball",
          "[map_files][octomap]") {
  const std::string dir = testing::TempDir("map_file_octomap");
  const std::vector<Eigen::Vector3d> cells = WriteBall(dir + "/ball.bt", dir + "/ball.ot");
  // A pose (position, full rotation) and a uniform scale.
  const Eigen::Vector3d position(30, 28, 4);
  const double yaw = 35, pitch = 10, roll = -20, scale = 1.5;
  const Eigen::Matrix3d rotation =
      RotationFromRpy(roll * kPi / 180, pitch * kPi / 180, yaw * kPi / 180);
  const std::string file = GENERATE(as<std::string>{}, "ball.bt", "ball.ot");
  // Chunks of 1 box (each box its own obstacle), 7 and the default 64: the same answers.
  const int per_chunk = GENERATE(1, 7, 64);
  const auto scenario = Load(
      "name: ball\nbounds: {min: [0, 0, 0], max: [60, 60, 30]}\nstart: [5, 5, 5]\n"
      "goal: [55, 55, 5]\nmaps:\n  - {file: " +
          file +
          ", name: ball, position: [30, 28, 4], "
          "rpy: [-20, 10, 35], scale: 1.5, max_boxes_per_chunk: " +
          std::to_string(per_chunk) + "}\n",
      dir);
  REQUIRE(scenario->map_files().size() == 1);
  const MapFileSummary& summary = scenario->map_files()[0].summary;
  CHECK(summary.kind == MapFileKind::kOctomap);
  CHECK(summary.voxels == static_cast<long long>(cells.size()));
  CHECK(summary.resolution_m == kRes);
  // Merged: far fewer boxes than voxels; chunks of at most per_chunk boxes.
  CHECK(summary.boxes * 4 < summary.voxels);
  // Median cuts: at least ceil(boxes / per_chunk) chunks, at most twice that.
  const long long fewest = (summary.boxes + per_chunk - 1) / per_chunk;
  CHECK(summary.obstacles >= fewest);
  CHECK(summary.obstacles <= 2 * fewest);
  CHECK(scenario->num_static() == summary.obstacles);
  long long boxes = 0;
  for (const Obstacle& o : scenario->obstacles()) {
    REQUIRE(o.shape.type == ShapeType::kBoxSet);
    CHECK(static_cast<int>(o.shape.boxes->centers.size()) <= per_chunk);
    boxes += static_cast<long long>(o.shape.boxes->centers.size());
  }
  CHECK(boxes == summary.boxes);

  std::vector<Eigen::Vector3d> world_cells;
  for (const Eigen::Vector3d& c : cells) world_cells.push_back(position + rotation * (scale * c));
  const Eigen::Vector3d half = Eigen::Vector3d::Constant(0.5 * kRes * scale);
  const Eigen::Vector3d ball = position + rotation * (scale * kBallCenterFile);

  World world(scenario, 0.3);
  Rng rng(7);
  double worst_union = 0, worst_ball = 0;
  for (int k = 0; k < 400; ++k) {
    const Eigen::Vector3d dir3 =
        Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
    const Eigen::Vector3d p = ball + dir3 * rng.Uniform(0.2 * scale * kBallRadius, 12.0);
    const double truth = VoxelUnionDistance(world_cells, rotation, half, p);
    const double got = world.MinClearance(p) + 0.3;
    if (truth > 0) worst_union = std::max(worst_union, std::abs(got - truth));
    if (truth > 0) CHECK(got == Approx(truth).margin(1e-9));
    if (truth <= 0) CHECK(got <= 0);
    CHECK(got == Approx(ExhaustiveClearance(world, p) + 0.3).margin(0));
    // The ball itself: the voxels hold every cell centre inside it, so they reach within a
    // cell's half diagonal of its surface (scaled).
    const double ball_distance = (p - ball).norm() - scale * kBallRadius;
    if (ball_distance > 0) {
      worst_ball = std::max(worst_ball, std::abs(got - ball_distance));
      CHECK(std::abs(got - ball_distance) <= scale * kRes * std::sqrt(3.0));
    }
  }
  WARN("octomap ball: worst |clearance - voxel union| "
       << worst_union << " m, worst |clearance - ball| " << worst_ball << " m");

  // Rays: the 34 directions of the observation's sensor, from points around the ball.
  const RayScene scene = RayScene::FromWorld(world, RayTargets::kStatic);
  for (int k = 0; k < 60; ++k) {
    const Eigen::Vector3d o =
        ball + Eigen::Vector3d(rng.Uniform(-9, 9), rng.Uniform(-9, 9), rng.Uniform(-9, 9));
    if (VoxelUnionDistance(world_cells, rotation, half, o) <= 0) continue;
    const Eigen::Vector3d d =
        Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
    const double truth = VoxelUnionRay(world_cells, rotation, half, o, d, 20.0);
    CHECK(scene.Cast(o, d, 20.0) == Approx(truth).margin(1e-9));
    CHECK(RayCast(world, o, d, 20.0, RayTargets::kStatic) == Approx(truth).margin(1e-9));
  }
}

TEST_CASE("drop_isolated_voxels drops speckle and nothing else", "[map_files][octomap]") {
  const std::string dir = testing::TempDir("map_file_speckle");
  WriteBall(dir + "/ball.bt", dir + "/ball.ot");
  octomap::OcTree tree(kRes);
  REQUIRE(tree.readBinary(dir + "/ball.bt"));
  // Three lone voxels, and a pair of touching ones (diagonal neighbours: kept).
  for (const octomap::point3d& p :
       {octomap::point3d(9.1, 9.1, 9.1), octomap::point3d(-7.1, 3.1, 1.1),
        octomap::point3d(4.1, -9.1, 6.1), octomap::point3d(8.1, -8.1, 2.1),
        octomap::point3d(8.1 + kRes, -8.1 + kRes, 2.1 + kRes)}) {
    tree.updateNode(p, true);
  }
  REQUIRE(tree.writeBinary(dir + "/speckled.bt"));
  const auto load = [&](const std::string& file, const std::string& extra) {
    return Load(
        "name: s\nbounds: {min: [-20, -20, -20], max: [60, 60, 30]}\nmin_altitude: -20\n"
        "start: [50, 50, 5]\ngoal: [55, 55, 5]\nmaps:\n  - {file: " +
            file + extra + "}\n",
        dir);
  };
  const auto ball = load("ball.bt", "");
  const auto kept = load("speckled.bt", "");
  const auto dropped = load("speckled.bt", ", drop_isolated_voxels: true");
  const MapFileSummary& b = ball->map_files()[0].summary;
  CHECK(kept->map_files()[0].summary.voxels == b.voxels + 5);
  CHECK(kept->map_files()[0].summary.dropped_voxels == 0);
  const MapFileSummary& d = dropped->map_files()[0].summary;
  CHECK(d.voxels == b.voxels + 5);
  CHECK(d.dropped_voxels == 3);
  CHECK(d.boxes == b.boxes + 2);
}

TEST_CASE("MergeVoxels covers exactly the cells with disjoint boxes", "[map_files][octomap]") {
  Rng rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    std::set<std::tuple<int, int, int>> truth;
    std::vector<Eigen::Vector3i> cells;
    const int n = 1 + static_cast<int>(rng.Uniform(0, 400));
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector3i c(static_cast<int>(rng.Uniform(100, 112)),
                              static_cast<int>(rng.Uniform(50, 58)),
                              static_cast<int>(rng.Uniform(7, 12)));
      cells.push_back(c);
      truth.insert({c.x(), c.y(), c.z()});
    }
    std::set<std::tuple<int, int, int>> covered;
    long long total = 0;
    for (const VoxelBox& b : MergeVoxels(cells)) {
      for (int z = 0; z < b.size.z(); ++z)
        for (int y = 0; y < b.size.y(); ++y)
          for (int x = 0; x < b.size.x(); ++x) {
            covered.insert({b.lo.x() + x, b.lo.y() + y, b.lo.z() + z});
            ++total;
          }
    }
    CHECK(covered == truth);
    CHECK(total == static_cast<long long>(truth.size()));  // disjoint
  }
  // A solid block is one box.
  std::vector<Eigen::Vector3i> block;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 6; ++x) block.emplace_back(x, y, z);
  const std::vector<VoxelBox> one = MergeVoxels(block);
  REQUIRE(one.size() == 1);
  CHECK(one[0].size == Eigen::Vector3i(6, 5, 4));
}

// ---- Meshes ------------------------------------------------------------------------------

// A unit cube [-1, 1]³ as OBJ text (12 triangles, outward).
std::string CubeObj() {
  return "# cube\n"
         "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n"
         "f 1 3 2\nf 1 4 3\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
         "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n";
}

const Eigen::Vector3d kTet[4] = {{0, 0, 0}, {3, 0, 0}, {0, 2, 0}, {0, 0, 4}};
const int kTetFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string TetStl() {
  std::string s = "solid tet\n";
  for (const auto& f : kTetFaces) {
    s += " facet normal 0 0 0\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d& v = kTet[f[k]];
      s += "   vertex " + std::to_string(v.x()) + " " + std::to_string(v.y()) + " " +
           std::to_string(v.z()) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid tet\n";
}

std::string TetPly() {
  std::string s =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\n"
      "property float z\nelement face 4\nproperty list uchar int vertex_indices\n"
      "end_header\n";
  for (const auto& v : kTet) {
    s += std::to_string(v.x()) + " " + std::to_string(v.y()) + " " + std::to_string(v.z()) + "\n";
  }
  for (const auto& f : kTetFaces) {
    s += "3 " + std::to_string(f[0]) + " " + std::to_string(f[1]) + " " + std::to_string(f[2]) +
         "\n";
  }
  return s;
}

// Point-triangle distance another way: the projection onto the plane when it falls inside
// (same-side tests), else the nearest of the three edges.
double TriangleDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                        const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a).normalized();
  const Eigen::Vector3d q = p - n * n.dot(p - a);
  const auto same = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    return (v - u).cross(q - u).dot(n) >= 0;
  };
  if (same(a, b) && same(b, c) && same(c, a)) return std::abs(n.dot(p - a));
  const auto segment = [&](const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
    const double s = std::clamp((p - u).dot(v - u) / (v - u).squaredNorm(), 0.0, 1.0);
    return (p - (u + s * (v - u))).norm();
  };
  return std::min({segment(a, b), segment(b, c), segment(c, a)});
}

TEST_CASE("A mesh cube: clearance and rays exact against the box's closed forms, posed and scaled",
          "[map_files][mesh]") {
  const std::string dir = testing::TempDir("map_file_cube");
  WriteText(dir + "/cube.obj", CubeObj());
  const Eigen::Vector3d position(20, 25, 8);
  const Eigen::Vector3d scale(3, 2, 1.5);
  const Eigen::Matrix3d rotation = RotationFromRpy(15 * kPi / 180, -25 * kPi / 180, 40 * kPi / 180);
  const auto scenario = Load(
      "name: cube\nbounds: {min: [0, 0, 0], max: [60, 60, 30]}\nstart: [5, 5, 5]\n"
      "goal: [55, 55, 5]\nmaps:\n  - {file: cube.obj, position: [20, 25, 8], rpy: [15, -25, 40], "
      "scale: [3, 2, 1.5], max_triangles_per_chunk: 2}\n",
      dir);
  const MapFileSummary& summary = scenario->map_files()[0].summary;
  CHECK(summary.kind == MapFileKind::kMesh);
  CHECK(summary.triangles == 12);
  // 12 triangles, at most 2 a chunk (median cuts: 6 + 6, 3 + 3, then 1 + 2).
  CHECK(summary.obstacles == 8);
  size_t triangles = 0;
  for (const Obstacle& o : scenario->obstacles()) {
    REQUIRE(o.shape.type == ShapeType::kMesh);
    CHECK(o.shape.mesh->triangles.size() <= 2);
    triangles += o.shape.mesh->triangles.size();
  }
  CHECK(triangles == 12);
  World world(scenario, 0.0);
  Rng rng(3);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d q(rng.Uniform(-8, 8), rng.Uniform(-8, 8), rng.Uniform(-8, 8));
    const Eigen::Vector3d p = position + q;
    const Eigen::Vector3d local = rotation.transpose() * q;
    const double sdf = test::SdfBox(local, scale);
    // A surface: outside, the box distance; inside, the distance to the nearest face.
    const double truth = std::abs(sdf);
    CHECK(world.MinClearance(p) == Approx(truth).margin(1e-12));
    ObstacleClearance nearest[1];
    REQUIRE(world.NearestK(p, 1, nearest) == 1);
    CHECK((nearest[0].nearest_point - p).norm() == Approx(truth).margin(1e-12));
    CHECK(test::SdfBox(rotation.transpose() * (nearest[0].nearest_point - position), scale) ==
          Approx(0).margin(1e-12));
    // Rays from outside: the slab method.
    if (sdf <= 0) continue;
    const Eigen::Vector3d d =
        Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
    const Eigen::Vector3d e = rotation.transpose() * d;
    double lo = -kInf, hi = kInf;
    for (int a = 0; a < 3; ++a) {
      double t1 = (-scale[a] - local[a]) / e[a], t2 = (scale[a] - local[a]) / e[a];
      if (t1 > t2) std::swap(t1, t2);
      lo = std::max(lo, t1);
      hi = std::min(hi, t2);
    }
    const double ray_truth = (lo <= hi && hi >= 0) ? std::min(std::max(lo, 0.0), 30.0) : 30.0;
    CHECK(RayCast(world, p, d, 30.0, RayTargets::kStatic) == Approx(ray_truth).margin(1e-9));
  }
  // The UAV sphere of radius r: clearance less r, negative through the surface.
  World fat(scenario, 0.5);
  const Eigen::Vector3d on_face = position + rotation * Eigen::Vector3d(3.2, 0, 0);
  CHECK(fat.MinClearance(on_face) == Approx(0.2 - 0.5).margin(1e-12));
}

TEST_CASE("A mesh tetrahedron (STL and PLY): clearance against point-triangle distances",
          "[map_files][mesh]") {
  const std::string dir = testing::TempDir("map_file_tet");
  WriteText(dir + "/tet.stl", TetStl());
  WriteText(dir + "/tet.ply", TetPly());
  const std::string file = GENERATE(as<std::string>{}, "tet.stl", "tet.ply");
  const auto scenario = Load(
      "name: tet\nbounds: {min: [0, 0, 0], max: [60, 60, 30]}\nstart: [5, 5, 5]\n"
      "goal: [55, 55, 5]\nmaps:\n  - {file: " +
          file + ", position: [30, 30, 10], yaw: 90}\n",
      dir);
  CHECK(scenario->map_files()[0].summary.triangles == 4);
  const Eigen::Matrix3d rotation = RotationFromRpy(0, 0, kPi / 2);
  Eigen::Vector3d v[4];
  for (int k = 0; k < 4; ++k) v[k] = Eigen::Vector3d(30, 30, 10) + rotation * kTet[k];
  World world(scenario, 0.25);
  Rng rng(5);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector3d p =
        Eigen::Vector3d(30, 30, 10) +
        Eigen::Vector3d(rng.Uniform(-6, 6), rng.Uniform(-6, 6), rng.Uniform(-4, 8));
    double truth = kInf;
    for (const auto& f : kTetFaces)
      truth = std::min(truth, TriangleDistance(p, v[f[0]], v[f[1]], v[f[2]]));
    CHECK(world.MinClearance(p) == Approx(truth - 0.25).margin(1e-9));
  }
}

// ---- Errors --------------------------------------------------------------------------------

std::string MapScenario(const std::string& entry) {
  return "name: bad\nbounds: {min: [0, 0, 0], max: [60, 60, 30]}\nstart: [5, 5, 5]\n"
         "goal: [55, 55, 5]\nmaps:\n  - " +
         entry + "\n";
}

TEST_CASE("Missing, truncated and malformed map files are one-line ConfigErrors naming the file",
          "[map_files][errors]") {
  const std::string dir = testing::TempDir("map_file_errors");
  const auto load = [&](const std::string& entry) { Load(MapScenario(entry), dir); };
  const std::string d = dir + "/";
  REQUIRE_THROWS_WITH(load("{file: nowhere.bt}"), d + "nowhere.bt: no such map file");
  REQUIRE_THROWS_WITH(load("{file: x.xyz}"), d + "x.xyz: no such map file");
  WriteText(d + "x.xyz", "data");
  REQUIRE_THROWS_WITH(
      load("{file: x.xyz}"),
      d + "x.xyz: unknown map format '.xyz' (expected .bt, .ot, .obj, .stl or .ply)");
  WriteText(d + "empty.obj", "");
  REQUIRE_THROWS_WITH(load("{file: empty.obj}"), d + "empty.obj: the map file is empty");

  WriteBall(d + "ball.bt", d + "ball.ot");
  const std::string bt = ReadBytes(d + "ball.bt");
  const std::string ot = ReadBytes(d + "ball.ot");
  WriteText(d + "cut.bt", bt.substr(0, bt.size() - 7));
  REQUIRE_THROWS_WITH(load("{file: cut.bt}"), d + "cut.bt: truncated: the tree data ends at byte " +
                                                  std::to_string(bt.size() - 7) + " inside a node");
  WriteText(d + "cut.ot", ot.substr(0, ot.size() - 3));
  REQUIRE_THROWS_WITH(load("{file: cut.ot}"), d + "cut.ot: truncated: the tree data ends at byte " +
                                                  std::to_string(ot.size() - 3) + " inside a node");
  WriteText(d + "head.bt", bt.substr(0, 20));
  REQUIRE_THROWS_WITH(load("{file: head.bt}"),
                      d + "head.bt: not a .bt (binary OctoMap) file: the header ends before its "
                          "'data' line");
  WriteText(d + "text.bt", "hello\nworld\n");
  REQUIRE_THROWS_WITH(load("{file: text.bt}"),
                      d + "text.bt: not a .bt (binary OctoMap) file: the first line is not "
                          "'# Octomap OcTree binary file'");
  // A node with children below depth 16: 0xFF bytes all the way down.
  WriteText(d + "deep.bt", "# Octomap OcTree binary file\nid OcTree\nsize 1\nres 0.1\ndata\n" +
                               std::string(40, '\xff'));
  REQUIRE_THROWS_WITH(load("{file: deep.bt}"),
                      d + "deep.bt: malformed: a node at byte 89 has children below the tree's "
                          "depth of 16");
  WriteText(d + "res.bt", "# Octomap OcTree binary file\nid OcTree\nres -1\ndata\n\x00\x00");
  REQUIRE_THROWS_WITH(load("{file: res.bt}"),
                      d + "res.bt: header: res must be a resolution in [1e-4, 1e3] m, got -1");
  WriteText(d + "free.bt", std::string("# Octomap OcTree binary file\nid OcTree\nres 0.1\ndata\n") +
                               std::string("\x55\x55", 2));  // eight free leaves
  REQUIRE_THROWS_WITH(load("{file: free.bt}"),
                      d + "free.bt: no occupied voxel (at occupancy_threshold 0.5)");
  WriteText(d + "kind.ot", "# Octomap OcTree file\nid CountingOcTree\nres 0.1\ndata\n");
  REQUIRE_THROWS_WITH(load("{file: kind.ot}"),
                      d + "kind.ot: unsupported tree type 'CountingOcTree' (expected OcTree or "
                          "ColorOcTree)");

  WriteText(d + "junk.stl",
            std::string("solid x\n facet normal 0 0 0\n  outer loop\n   vertex 1 2"));
  REQUIRE_THROWS_AS(load("{file: junk.stl}"), ConfigError);
  WriteText(d + "lines.obj", "v 0 0 0\nv 1 0 0\nl 1 2\n");
  REQUIRE_THROWS_AS(load("{file: lines.obj}"), ConfigError);
  WriteText(d + "nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
  REQUIRE_THROWS_AS(load("{file: nan.obj}"), ConfigError);
  for (const std::string bad : {"junk.stl", "lines.obj", "nan.obj"}) {
    try {
      load("{file: " + bad + "}");
    } catch (const ConfigError& e) {
      const std::string what = e.what();
      CHECK(what.rfind(d + bad + ": ", 0) == 0);
      CHECK(what.find('\n') == std::string::npos);
    }
  }

  // Truncated PLY files (assimp 5.2.5 crashed, aborted or hung on each: ply_file.cpp reads them).
  const std::string ply_head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  WriteText(d + "cut.ply", ply_head + std::string(20, '\0'));
  REQUIRE_THROWS_WITH(load("{file: cut.ply}"),
                      d + "cut.ply: truncated ply: 3 vertex elements do not fit in the file");
  WriteText(d + "cutface.ply",
            ply_head + std::string(36, '\0') + std::string("\x03\x00\x00\x00\x00", 5));
  REQUIRE_THROWS_WITH(load("{file: cutface.ply}"),
                      d + "cutface.ply: truncated ply: the data ends at byte " +
                          std::to_string(ply_head.size() + 41) + " inside an element");
  WriteText(d + "nohead.ply", ply_head.substr(0, 60));
  REQUIRE_THROWS_WITH(load("{file: nohead.ply}"),
                      d + "nohead.ply: malformed ply: the header has no end_header line");
  const std::string ascii_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  WriteText(d + "nofaces.ply", ascii_head + "0 0 0\n1 0 0\n0 1 0\n");
  REQUIRE_THROWS_WITH(load("{file: nofaces.ply}"),
                      d + "nofaces.ply: truncated ply: the data ends at byte " +
                          std::to_string(ascii_head.size() + 18) + " before the last element");
  WriteText(d + "index.ply", ascii_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n");
  REQUIRE_THROWS_WITH(load("{file: index.ply}"),
                      d + "index.ply: malformed: face 0 names a missing vertex");
  WriteText(d + "many.ply",
            "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
            "property float x\nproperty float y\nproperty float z\nend_header\n");
  REQUIRE_THROWS_WITH(
      load("{file: many.ply}"),
      d + "many.ply: truncated ply: 4000000000 vertex elements do not fit in the file");

  // The entry's own keys: the scenario's errors.
  WriteText(d + "cube.obj", CubeObj());
  const std::string yaml = d + "scenario.yaml";
  REQUIRE_THROWS_WITH(load("{file: cube.obj, scale: 0}"), yaml + ": maps[0].scale: must be > 0");
  REQUIRE_THROWS_WITH(load("{file: cube.obj, yaw: 3, rpy: [0, 0, 3]}"),
                      yaml + ": maps[0].rpy: give yaw or rpy, not both");
  REQUIRE_THROWS_WITH(
      load("{file: cube.obj, occupancy_threshold: 0.7}"),
      yaml + ": maps[0].occupancy_threshold: applies to OctoMap files (.bt, .ot) only");
  REQUIRE_THROWS_WITH(
      load("{file: cube.obj, drop_isolated_voxels: true}"),
      yaml + ": maps[0].drop_isolated_voxels: applies to OctoMap files (.bt, .ot) only");
  REQUIRE_THROWS_WITH(load("{file: ball.bt, occupancy_threshold: 1}"),
                      yaml + ": maps[0].occupancy_threshold: must be in (0, 1), got 1");
  REQUIRE_THROWS_WITH(load("{file: cube.obj, colour: red}"),
                      Catch::Contains("maps[0]") && Catch::Contains("colour"));
  // Start inside the map's solid voxels.
  REQUIRE_THROWS_WITH(Load("name: in\nbounds: {min: [-9, -9, -9], max: [60, 60, 30]}\n"
                           "min_altitude: -9\nstart: [1, -2, 3]\n"
                           "goal: [55, 55, 5]\nmaps: [{file: ball.bt, name: ball}]\n",
                           dir),
                      Catch::Contains("start: inside obstacle 'ball_v"));
}

}  // namespace
}  // namespace uavnav::geometry
