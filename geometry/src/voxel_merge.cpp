// Greedy merging of occupied voxels into disjoint boxes (map_file.h, MergeVoxels).
#include <algorithm>
#include <cstdint>
#include <unordered_set>

#include "uavnav/geometry/map_file.h"

namespace uavnav::geometry {
namespace {

// (z, y, x) packed so that ascending keys are (z, y, x) order.
uint64_t Pack(int x, int y, int z) {
  return (static_cast<uint64_t>(z) << 32) | (static_cast<uint64_t>(y) << 16) |
         static_cast<uint64_t>(x);
}

}  // namespace

std::vector<VoxelBox> MergeVoxels(std::vector<Eigen::Vector3i> cells) {
  std::vector<uint64_t> keys;
  keys.reserve(cells.size());
  for (const Eigen::Vector3i& c : cells) {
    keys.push_back(Pack(c.x() & 0xFFFF, c.y() & 0xFFFF, c.z() & 0xFFFF));
  }
  cells.clear();
  cells.shrink_to_fit();
  std::sort(keys.begin(), keys.end());
  keys.erase(std::unique(keys.begin(), keys.end()), keys.end());
  // The cells not yet claimed by a box.
  std::unordered_set<uint64_t> free_cells(keys.begin(), keys.end());
  const auto open = [&](int x, int y, int z) {
    return x <= 0xFFFF && y <= 0xFFFF && z <= 0xFFFF && free_cells.count(Pack(x, y, z)) > 0;
  };
  std::vector<VoxelBox> boxes;
  for (const uint64_t key : keys) {
    if (free_cells.count(key) == 0) continue;
    const int x0 = static_cast<int>(key & 0xFFFF);
    const int y0 = static_cast<int>((key >> 16) & 0xFFFF);
    const int z0 = static_cast<int>(key >> 32);
    int nx = 1;
    while (open(x0 + nx, y0, z0)) ++nx;
    const auto row_open = [&](int y, int z) {
      for (int x = x0; x < x0 + nx; ++x) {
        if (!open(x, y, z)) return false;
      }
      return true;
    };
    int ny = 1;
    while (row_open(y0 + ny, z0)) ++ny;
    int nz = 1;
    const auto layer_open = [&](int z) {
      for (int y = y0; y < y0 + ny; ++y) {
        if (!row_open(y, z)) return false;
      }
      return true;
    };
    while (layer_open(z0 + nz)) ++nz;
    for (int z = z0; z < z0 + nz; ++z) {
      for (int y = y0; y < y0 + ny; ++y) {
        for (int x = x0; x < x0 + nx; ++x) free_cells.erase(Pack(x, y, z));
      }
    }
    VoxelBox box;
    box.lo = Eigen::Vector3i(x0, y0, z0);
    box.size = Eigen::Vector3i(nx, ny, nz);
    boxes.push_back(box);
  }
  return boxes;
}

}  // namespace uavnav::geometry
