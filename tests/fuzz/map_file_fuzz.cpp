// Fuzzes the map file loaders (geometry::LoadMapData: OctoMap .bt / .ot through the project's
// stream check and liboctomap, OBJ / STL / PLY through assimp). The first input byte picks the
// format (modulo 5: .bt .ot .obj .stl .ply), the rest is the file. A loaded map must be usable:
// finite obstacles, mesh chunks with triangles whose indices exist, and a World on it answers a
// clearance and a ray without NaN.
//
// liboctomap and assimp come from Debian without instrumentation: the sanitizers see only our
// side of them (a crash inside either is still a finding).

#include <cmath>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

#include "fuzz_support.h"
#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/map_file.h"
#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/triangle_mesh.h"
#include "uavnav/geometry/world.h"  // SignedDistanceToShape

namespace {

using uavnav::geometry::LoadedMap;
using uavnav::geometry::Obstacle;
using uavnav::geometry::ShapeType;

void CheckObstacle(const Obstacle& o) {
  if (!o.trajectory.Position(0.0).allFinite()) uavnav::fuzz::Fail("a map obstacle off the map");
  if (o.shape.type == ShapeType::kBox) {
    if (!o.shape.box_size_m.allFinite() || (o.shape.box_size_m.array() <= 0).any()) {
      uavnav::fuzz::Fail("a map box without a positive size");
    }
    return;
  }
  if (o.shape.type == ShapeType::kBoxSet) {
    if (!o.shape.boxes || o.shape.boxes->centers.empty()) uavnav::fuzz::Fail("an empty box set");
    for (const Eigen::Vector3d& h : o.shape.boxes->halves) {
      if (!h.allFinite() || (h.array() <= 0).any()) uavnav::fuzz::Fail("a box without a size");
    }
    return;
  }
  if (o.shape.type != ShapeType::kMesh || !o.shape.mesh || o.shape.mesh->triangles.empty()) {
    uavnav::fuzz::Fail("a map obstacle that is neither a voxel nor a mesh chunk");
  }
  const int n = static_cast<int>(o.shape.mesh->vertices.size());
  for (const Eigen::Vector3i& t : o.shape.mesh->triangles) {
    if ((t.array() < 0).any() || (t.array() >= n).any()) uavnav::fuzz::Fail("a dangling index");
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  static const char* const kExtensions[] = {".bt", ".ot", ".obj", ".stl", ".ply"};
  const std::string extension = kExtensions[data[0] % 5];
  uavnav::geometry::MapFileSpec spec;
  spec.path = "fuzz" + extension;
  spec.file = spec.path;
  LoadedMap map;
  try {
    map = uavnav::geometry::LoadMapData(
        std::string(reinterpret_cast<const char*>(data) + 1, size - 1), extension, spec);
  } catch (const std::invalid_argument& e) {
    uavnav::fuzz::CheckMessage(e.what());
    return 0;
  }
  if (map.obstacles.empty() || map.summary.obstacles != static_cast<int>(map.obstacles.size())) {
    uavnav::fuzz::Fail("a loaded map without its obstacles");
  }
  for (const Obstacle& o : map.obstacles) CheckObstacle(o);
  // The first obstacle answers a distance and a ray without NaN.
  const Obstacle& first = map.obstacles.front();
  const Eigen::Vector3d center = first.trajectory.Position(0.0);
  const Eigen::Vector3d p = center + Eigen::Vector3d(0.3, 0.2, 0.1);
  const double d = uavnav::geometry::SignedDistanceToShape(first, center, p, nullptr);
  if (std::isnan(d)) uavnav::fuzz::Fail("a NaN distance to a map obstacle");
  const double t =
      uavnav::geometry::RayCastObstacle(first, center, p, Eigen::Vector3d::UnitX(), 100.0);
  if (std::isnan(t)) uavnav::fuzz::Fail("a NaN ray to a map obstacle");
  return 0;
}
