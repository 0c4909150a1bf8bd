// World's queries through the spatial index (DESIGN §15): the static obstacles' and the dynamic
// pool's bounding-volume hierarchies, built once per Scenario (world.cpp), read here. Every
// query answers what the unindexed one answers, bit for bit: a box test only rules out
// obstacles that the unindexed query's own bounds would also rule out, with 1 µm more slack.
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "uavnav/geometry/world.h"
#include "world_impl.h"

namespace uavnav::geometry {
namespace {

// UAVNAV_SPATIAL_INDEX=0|off turns the index off for Worlds built from then on.
bool IndexFromEnvironment() {
  const char* value = std::getenv("UAVNAV_SPATIAL_INDEX");
  return value == nullptr || !(std::strcmp(value, "0") == 0 || std::strcmp(value, "off") == 0);
}

std::atomic<bool>& IndexDefault() {
  static std::atomic<bool> on{IndexFromEnvironment()};
  return on;
}

// One entry of the best-first search: a tree node (by its box) or an active obstacle (by its
// staged bound), smallest bound first.
struct Entry {
  double bound;
  int index;    // node index in its tree, or the obstacle's rank in active()
  char tree;    // 0 static, 1 dynamic (nodes only)
  bool is_node;
  Stage stage;  // obstacles only
  Eigen::Vector3d center;  // a moving obstacle's centre once evaluated
};

// A binary heap of Entries in a SmallBuffer, smallest bound on top.
class EntryHeap {
 public:
  void Push(const Entry& e) {
    entries_.push_back(e);
    std::push_heap(entries_.begin(), entries_.end(), Later);
  }
  const Entry& Top() { return entries_[0]; }
  Entry Pop() {
    std::pop_heap(entries_.begin(), entries_.end(), Later);
    const Entry e = entries_[entries_.size() - 1];
    entries_.pop_back();
    return e;
  }
  bool empty() const { return entries_.empty(); }

 private:
  static bool Later(const Entry& a, const Entry& b) { return a.bound > b.bound; }
  SmallBuffer<Entry, 48> entries_;
};

}  // namespace

bool SpatialIndexDefault() { return IndexDefault().load(std::memory_order_relaxed); }

void SetSpatialIndexDefault(bool on) { IndexDefault().store(on, std::memory_order_relaxed); }

std::shared_ptr<const AabbTree> World::static_index() const {
  return indexed_ ? impl_->geometry->static_tree : nullptr;
}

void World::IndexedNearestK(const Eigen::Vector3d& p, double t, int k, bool static_only,
                            ObstacleClearance* all, int* num_all, ObstacleClearance* moving,
                            int* num_moving) const {
  const auto& obstacles = scenario_->obstacles();
  const ObstacleGeometry& geometry = *impl_->geometry;
  const AabbTree* trees[2] = {geometry.static_tree.get(), geometry.dynamic_tree.get()};
  const double reach = uav_radius_ + kBoundSlackM;
  // A node's box holds every shape of its subtree wherever it can be: its signed distance less
  // the UAV radius bounds their clearances (and the staged bounds below), with 1 µm more slack.
  const double node_reach = reach + kBoundSlackM;
  const auto node_entry = [&](int tree, int node) {
    const AabbTree::Node& n = trees[tree]->nodes()[node];
    return Entry{SignedDistanceToBox(n.lo, n.hi, p) - node_reach, node, static_cast<char>(tree),
                 true, Stage::kSweep, Eigen::Vector3d::Zero()};
  };
  EntryHeap heap;
  for (int tree = 0; tree < (static_only ? 1 : 2); ++tree) {
    if (!trees[tree]->empty()) heap.Push(node_entry(tree, 0));
  }
  // Best first, as CulledNearestK: an entry is needed while its bound does not exceed the k-th
  // clearance found so far of a list it could enter; the bounds popped ascend, so once neither
  // list can take one, none can.
  while (!heap.empty()) {
    const Entry& top = heap.Top();
    const bool for_all = !(top.bound > KthDistance(all, *num_all, k));
    const bool for_moving = moving && !(top.bound > KthDistance(moving, *num_moving, k));
    if (!for_all && !for_moving) break;
    Entry e = heap.Pop();
    if (e.is_node) {
      // The static tree holds no dynamic obstacle: only the full list can take from it.
      if (!for_all && e.tree == 0) continue;
      const AabbTree& tree = *trees[static_cast<int>(e.tree)];
      const AabbTree::Node& node = tree.nodes()[e.index];
      if (node.count == 0) {
        heap.Push(node_entry(e.tree, node.begin));
        heap.Push(node_entry(e.tree, node.begin + 1));
        continue;
      }
      for (int item = node.begin; item < node.begin + node.count; ++item) {
        const int i = tree.items()[item];
        const int rank = rank_[i];
        if (rank < 0) continue;  // not in this episode
        if (posed_[i]) {
          const Stage stage =
              geometry.shape[i].type == ShapeType::kSphere ? Stage::kTight : Stage::kCheap;
          heap.Push({ShapeDistanceLowerBound(geometry, i, p - centers_[i]) - reach, rank, 0,
                     false, stage, centers_[i]});
        } else {
          heap.Push({SweepDistanceLowerBound(geometry, i, p, 0.0) - reach, rank, 0, false,
                     Stage::kSweep, Eigen::Vector3d::Zero()});
        }
      }
      continue;
    }
    const int i = active_[e.index];
    if (!for_all && !obstacles[i].dynamic) continue;
    if (e.stage != Stage::kTight) {
      if (e.stage == Stage::kSweep) e.center = trajectories_[i].Position(t);
      e.bound = ShapeSignedDistance(geometry, i, p - e.center) - reach;
      e.stage = Stage::kTight;
      heap.Push(e);
      continue;
    }
    const ObstacleClearance exact = posed_[i] ? Query(i, p, centers_[i], impl_->poses[i])
                                              : ClearanceToAtCenter(i, p, e.center);
    InsertRanked(exact, rank_, k, all, num_all);
    if (moving && obstacles[i].dynamic) InsertRanked(exact, rank_, k, moving, num_moving);
  }
}

void World::ForEachWithin(const Eigen::Vector3d& p, double range_m, double extrapolation_s,
                          ObstacleVisitor visit) const {
  if (!indexed_ || exhaustive_) {
    for (int i : active_) {
      if (SweepLowerBound(i, p, extrapolation_s) < range_m && !visit(i)) return;
    }
    return;
  }
  const ObstacleGeometry& geometry = *impl_->geometry;
  // SweepLowerBound ≥ the box's signed distance − UAV radius − 1 µm (− the extrapolation's
  // reach for a moving one): boxes farther than this hold nothing below range_m.
  const double static_reach = range_m + uav_radius_ + 2 * kBoundSlackM;
  const double dynamic_reach =
      static_reach + std::max(0.0, extrapolation_s) * max_speed_bound_ + kBoundSlackM;
  SmallBuffer<int, 64> ranks;
  const auto take = [&](int i) {
    if (rank_[i] >= 0 && SweepLowerBound(i, p, extrapolation_s) < range_m) {
      ranks.push_back(rank_[i]);
    }
    return true;
  };
  geometry.static_tree->VisitNear(p, static_reach, take);
  geometry.dynamic_tree->VisitNear(p, dynamic_reach, take);
  std::sort(ranks.begin(), ranks.end());
  for (int rank : ranks) {
    if (!visit(active_[rank])) return;
  }
}

void World::CandidatesNear(const Eigen::Vector3d& p, double range_m, double extrapolation_s,
                           std::vector<int>* out) const {
  out->clear();
  ForEachWithin(p, range_m, extrapolation_s, [out](int i) {
    out->push_back(i);
    return true;
  });
}

void World::ForEachOnRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         double max_range_m, bool static_only, ObstacleVisitor visit) const {
  const auto& obstacles = scenario_->obstacles();
  if (!indexed_ || exhaustive_) {
    for (int i : active_) {
      if (static_only && obstacles[i].dynamic) continue;
      if (!visit(i)) return;
    }
    return;
  }
  const Eigen::Vector3d inverse = direction.cwiseInverse();
  // The boxes grown by 1 µm and the range by 1 µm: a grazing ray rounds either way.
  const auto keep = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    return !(RayEntersBox(Eigen::Vector3d(lo.array() - kBoundSlackM),
                              Eigen::Vector3d(hi.array() + kBoundSlackM), origin, inverse) >
             max_range_m + kBoundSlackM);
  };
  SmallBuffer<int, 64> ranks;
  const auto take = [&](int i) {
    if (rank_[i] >= 0) ranks.push_back(rank_[i]);
    return true;
  };
  const ObstacleGeometry& geometry = *impl_->geometry;
  geometry.static_tree->Traverse(keep, take);
  if (!static_only) geometry.dynamic_tree->Traverse(keep, take);
  std::sort(ranks.begin(), ranks.end());
  for (int rank : ranks) {
    if (!visit(active_[rank])) return;
  }
}

double World::MinStaticClearance(const Eigen::Vector3d& p) const {
  const int num_static = scenario_->num_static();
  if (!indexed_ || exhaustive_) {
    double best = kInf;
    for (int i = 0; i < num_static; ++i) best = std::min(best, ClearanceTo(i, p).distance_m);
    return best;
  }
  // The smallest clearance, ties to the first index: the loop's min keeps the first of equals.
  ObstacleClearance nearest;
  int n = 0;
  IndexedNearestK(p, time_, 1, true, &nearest, &n, nullptr, nullptr);
  return n > 0 ? nearest.distance_m : kInf;
}

void World::ForEachStaticWithin(const Eigen::Vector3d& p, double range_m,
                                ObstacleVisitor visit) const {
  if (!indexed_ || exhaustive_) {
    for (int i = 0; i < scenario_->num_static(); ++i) {
      if (!visit(i)) return;
    }
    return;
  }
  impl_->geometry->static_tree->VisitNear(p, range_m + uav_radius_ + 2 * kBoundSlackM, visit);
}

void World::ForEachStaticNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     double range_m, ObstacleVisitor visit) const {
  if (!indexed_ || exhaustive_) {
    for (int i = 0; i < scenario_->num_static(); ++i) {
      if (!visit(i)) return;
    }
    return;
  }
  impl_->geometry->static_tree->VisitNearSegment(a, b, range_m + uav_radius_ + 2 * kBoundSlackM,
                                                 visit);
}

}  // namespace uavnav::geometry
