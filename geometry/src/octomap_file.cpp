// OctoMap files (.bt, .ot) as chunks of merged boxes (map_file.h).
//
// liboctomap reads a tree's data without checking the stream: a truncated file makes it read
// garbage (and recurse without a depth limit), so the header and the node stream are checked
// here first, without allocating, and only a well-formed stream is handed to it.
#include <octomap/ColorOcTree.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <string>
#include <unordered_set>
#include <vector>

#include "map_file_internal.h"
#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/map_file.h"

namespace uavnav::geometry::internal {
namespace {

using core::FormatNumber;

constexpr int kTreeDepth = 16;  // octomap's fixed depth: keys are 16 bits an axis
// Leaves up to this many cells a side are split into cells and merged; larger (pruned) ones
// are boxes of their own (already as coarse as the tree could make them).
constexpr int kMergeLeafCells = 8;

struct Header {
  std::string id;
  double resolution_m = 0.0;
  size_t data_offset = 0;
};

std::string Trimmed(std::string line) {
  while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) {
    line.pop_back();
  }
  return line;
}

// The text header: a first line naming the format, then "# ..." comments and "id", "size",
// "res" lines up to the line "data", after which the binary stream begins.
Header ReadHeader(const std::string& bytes, bool binary, const MapFileSpec& spec) {
  const char* kind = binary ? ".bt (binary OctoMap)" : ".ot (OctoMap)";
  const std::string first = binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
  Header h;
  size_t at = 0;
  bool seen_res = false;
  for (int line_number = 1;; ++line_number) {
    const size_t end = bytes.find('\n', at);
    if (end == std::string::npos || end - at > 4096) {
      FailMap(spec, std::string("not a ") + kind + " file: the header ends before its 'data' line");
    }
    const std::string line = Trimmed(bytes.substr(at, end - at));
    at = end + 1;
    if (line_number == 1) {
      if (line.compare(0, first.size(), first) != 0) {
        FailMap(spec,
                std::string("not a ") + kind + " file: the first line is not '" + first + "'");
      }
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "data") break;
    if (key == "id") {
      words >> h.id;
    } else if (key == "res") {
      seen_res = static_cast<bool>(words >> h.resolution_m);
    } else if (key != "size") {
      FailMap(spec, "header line " + std::to_string(line_number) + ": unknown key '" + key + "'");
    }
  }
  if (!seen_res || !std::isfinite(h.resolution_m) || !(h.resolution_m >= 1e-4) ||
      h.resolution_m > 1e3) {
    FailMap(spec, "header: res must be a resolution in [1e-4, 1e3] m, got " +
                      (seen_res ? FormatNumber(h.resolution_m) : std::string("none")));
  }
  if (h.id.empty()) FailMap(spec, "header: no 'id' line");
  h.data_offset = at;
  return h;
}

// Checks the node stream from `at` the way liboctomap reads it, without building anything:
// every byte it would read is there, and no node lies below the tree's depth. Returns the
// offset after the tree.
size_t CheckBinaryStream(const std::string& bytes, size_t at, const MapFileSpec& spec) {
  // .bt: per inner node two bytes, 2 bits a child (01 occupied leaf, 10 free leaf, 11 inner).
  struct Pending {
    int depth;
  };
  std::vector<Pending> stack = {{0}};
  while (!stack.empty()) {
    const int depth = stack.back().depth;
    stack.pop_back();
    if (at + 2 > bytes.size()) {
      FailMap(spec, "truncated: the tree data ends at byte " + std::to_string(bytes.size()) +
                        " inside a node");
    }
    const unsigned bits = static_cast<unsigned char>(bytes[at]) |
                          (static_cast<unsigned>(static_cast<unsigned char>(bytes[at + 1])) << 8);
    at += 2;
    // Children in reverse so that they come off the stack in the file's order.
    for (int child = 7; child >= 0; --child) {
      if (((bits >> (2 * child)) & 3u) != 3u) continue;
      if (depth + 1 >= kTreeDepth) {
        FailMap(spec, "malformed: a node at byte " + std::to_string(at - 2) +
                          " has children below the tree's depth of 16");
      }
      stack.push_back({depth + 1});
    }
  }
  return at;
}

size_t CheckDataStream(const std::string& bytes, size_t at, size_t value_bytes,
                       const MapFileSpec& spec) {
  // .ot: per node its value, then one byte with a bit per existing child.
  std::vector<int> stack = {0};
  while (!stack.empty()) {
    const int depth = stack.back();
    stack.pop_back();
    if (at + value_bytes + 1 > bytes.size()) {
      FailMap(spec, "truncated: the tree data ends at byte " + std::to_string(bytes.size()) +
                        " inside a node");
    }
    const unsigned bits = static_cast<unsigned char>(bytes[at + value_bytes]);
    at += value_bytes + 1;
    for (int child = 7; child >= 0; --child) {
      if (((bits >> child) & 1u) == 0) continue;
      if (depth + 1 > kTreeDepth) {
        FailMap(spec, "malformed: a node at byte " + std::to_string(at - value_bytes - 1) +
                          " has children below the tree's depth of 16");
      }
      stack.push_back(depth + 1);
    }
  }
  return at;
}

// The occupied leaves as cells (small leaves) and boxes (large ones), in grid units.
template <class Tree>
LoadedMap Convert(Tree& tree, const MapFileSpec& spec, double resolution_m) {
  tree.setOccupancyThres(spec.occupancy_threshold);
  LoadedMap map;
  map.summary.kind = MapFileKind::kOctomap;
  map.summary.resolution_m = resolution_m;
  std::vector<Eigen::Vector3i> cells;
  std::vector<VoxelBox> boxes;
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const int side = 1 << (kTreeDepth - static_cast<int>(it.getDepth()));
    ++map.summary.leaves;
    map.summary.voxels += static_cast<long long>(side) * side * side;
    // The leaf's lowest cell: its key less half its side (a leaf's key is its centre's).
    const octomap::OcTreeKey key = it.getKey();
    const int half = side / 2;
    const Eigen::Vector3i lo(key[0] - half, key[1] - half, key[2] - half);
    if (side <= kMergeLeafCells) {
      for (int z = 0; z < side; ++z) {
        for (int y = 0; y < side; ++y) {
          for (int x = 0; x < side; ++x) cells.emplace_back(lo.x() + x, lo.y() + y, lo.z() + z);
        }
      }
    } else {
      VoxelBox box;
      box.lo = lo;
      box.size = Eigen::Vector3i::Constant(side);
      boxes.push_back(box);
    }
  }
  if (map.summary.leaves == 0) {
    FailMap(spec, "no occupied voxel (at occupancy_threshold " +
                      FormatNumber(spec.occupancy_threshold) + ")");
  }
  if (spec.drop_isolated_voxels) {
    // Speckle: a single voxel with no occupied voxel among its 26 neighbours (a coarse leaf's
    // cells are each other's neighbours; leaves kept whole are kept).
    std::unordered_set<uint64_t> occupied;
    const auto pack = [](int x, int y, int z) {
      return (static_cast<uint64_t>(z & 0xFFFF) << 32) | (static_cast<uint64_t>(y & 0xFFFF) << 16) |
             static_cast<uint64_t>(x & 0xFFFF);
    };
    for (const Eigen::Vector3i& c : cells) occupied.insert(pack(c.x(), c.y(), c.z()));
    std::vector<Eigen::Vector3i> kept;
    kept.reserve(cells.size());
    for (const Eigen::Vector3i& c : cells) {
      bool neighbour = false;
      for (int dz = -1; dz <= 1 && !neighbour; ++dz)
        for (int dy = -1; dy <= 1 && !neighbour; ++dy)
          for (int dx = -1; dx <= 1 && !neighbour; ++dx) {
            if ((dx | dy | dz) == 0) continue;
            neighbour = occupied.count(pack(c.x() + dx, c.y() + dy, c.z() + dz)) > 0;
          }
      // Beside a leaf kept whole (its cells are not listed): within one cell of its box.
      for (size_t k = 0; k < boxes.size() && !neighbour; ++k) {
        const Eigen::Vector3i lo = boxes[k].lo.array() - 1;
        const Eigen::Vector3i hi = (boxes[k].lo + boxes[k].size).array();
        neighbour = (c.array() >= lo.array()).all() && (c.array() <= hi.array()).all();
      }
      if (neighbour) kept.push_back(c);
    }
    map.summary.dropped_voxels = static_cast<long long>(cells.size() - kept.size());
    cells.swap(kept);
    if (cells.empty() && boxes.empty()) {
      FailMap(spec, "no occupied voxel left after drop_isolated_voxels");
    }
  }
  for (const VoxelBox& box : MergeVoxels(std::move(cells))) boxes.push_back(box);
  map.summary.boxes = static_cast<long long>(boxes.size());

  // Chunks of at most spec.max_boxes_per_chunk boxes, by median cuts of their centres along
  // the longest axis (grid units, the file's frame): spatially coherent, so that the index
  // culls them; each chunk one obstacle, its boxes in its frame (the map's axes, its centre).
  const Eigen::Matrix3d rotation = MapRotation(spec);
  const double center_key = 32768.0;  // octomap's key of the cell whose low corner is at 0
  const auto local_center = [&](const VoxelBox& b) {  // file frame, metres, scaled
    return Eigen::Vector3d((resolution_m * (b.lo.cast<double>().array() - center_key +
                                            0.5 * b.size.cast<double>().array()))
                               .matrix()
                               .cwiseProduct(spec.scale));
  };
  std::vector<int> order(boxes.size());
  for (size_t k = 0; k < order.size(); ++k) order[k] = static_cast<int>(k);
  std::vector<std::pair<size_t, size_t>> chunks;
  const size_t limit = static_cast<size_t>(std::max(1, spec.max_boxes_per_chunk));
  std::vector<std::pair<size_t, size_t>> todo = {{0, order.size()}};
  while (!todo.empty()) {
    const auto [begin, end] = todo.back();
    todo.pop_back();
    if (end - begin <= limit) {
      chunks.emplace_back(begin, end);
      continue;
    }
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (size_t k = begin; k < end; ++k) {
      const Eigen::Vector3d c = local_center(boxes[order[k]]);
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
    int axis;
    (hi - lo).maxCoeff(&axis);
    const size_t mid = begin + (end - begin) / 2;
    std::nth_element(
        order.begin() + begin, order.begin() + mid, order.begin() + end,
        [&](int a, int b) { return local_center(boxes[a])[axis] < local_center(boxes[b])[axis]; });
    todo.emplace_back(mid, end);
    todo.emplace_back(begin, mid);
  }
  std::sort(chunks.begin(), chunks.end());

  Eigen::Vector3d lo_world = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi_world = -lo_world;
  map.obstacles.reserve(chunks.size());
  for (size_t c = 0; c < chunks.size(); ++c) {
    auto set = std::make_shared<BoxSet>();
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (size_t k = chunks[c].first; k < chunks[c].second; ++k) {
      const VoxelBox& b = boxes[order[k]];
      const Eigen::Vector3d half =
          (0.5 * resolution_m * b.size.cast<double>()).cwiseProduct(spec.scale);
      set->centers.push_back(local_center(b));
      set->halves.push_back(half);
      lo = lo.cwiseMin(set->centers.back() - half);
      hi = hi.cwiseMax(set->centers.back() + half);
    }
    const Eigen::Vector3d middle = 0.5 * (lo + hi);  // file frame
    for (Eigen::Vector3d& center : set->centers) center -= middle;
    set->Finalize();
    Obstacle o;
    o.name = spec.name + "_v" + std::to_string(c);
    o.shape.type = ShapeType::kBoxSet;
    o.shape.boxes = std::move(set);
    o.rotation = rotation;
    o.rpy_deg = spec.rpy_deg;
    TrajectoryParams q;
    q.center_m = spec.position_m + rotation * middle;
    o.trajectory = Trajectory(q);
    const Eigen::Vector3d e = o.shape.WorldHalfExtents(o.rotation);
    lo_world = lo_world.cwiseMin(q.center_m - e);
    hi_world = hi_world.cwiseMax(q.center_m + e);
    map.obstacles.push_back(std::move(o));
  }
  map.summary.obstacles = static_cast<int>(map.obstacles.size());
  map.summary.bounds_min_m = lo_world;
  map.summary.bounds_max_m = hi_world;
  return map;
}

}  // namespace

LoadedMap ReadOctomap(const std::string& bytes, bool binary, const MapFileSpec& spec) {
  const Header header = ReadHeader(bytes, binary, spec);
  if (binary) {
    CheckBinaryStream(bytes, header.data_offset, spec);
    octomap::OcTree tree(header.resolution_m);
    std::istringstream data(bytes.substr(header.data_offset));
    tree.readBinaryData(data);
    return Convert(tree, spec, header.resolution_m);
  }
  if (header.id == "OcTree") {
    CheckDataStream(bytes, header.data_offset, sizeof(float), spec);
    octomap::OcTree tree(header.resolution_m);
    std::istringstream data(bytes.substr(header.data_offset));
    tree.readData(data);
    return Convert(tree, spec, header.resolution_m);
  }
  if (header.id == "ColorOcTree") {
    CheckDataStream(bytes, header.data_offset, sizeof(float) + 3, spec);
    octomap::ColorOcTree tree(header.resolution_m);
    std::istringstream data(bytes.substr(header.data_offset));
    tree.readData(data);
    return Convert(tree, spec, header.resolution_m);
  }
  FailMap(spec, "unsupported tree type '" + header.id + "' (expected OcTree or ColorOcTree)");
}

}  // namespace uavnav::geometry::internal
