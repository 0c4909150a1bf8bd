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
  // An obstacle or a subtree is needed while its bound does not exceed the k-th clearance found
  // so far of a list it could enter (the static tree feeds only the full list); the lists only
  // shrink these limits, so what one rules out stays out.
  const auto limit = [&](bool dynamic) {
    const double for_all = KthDistance(all, *num_all, k);
    return dynamic && moving ? std::max(for_all, KthDistance(moving, *num_moving, k)) : for_all;
  };
  const auto exact = [&](int i, const Eigen::Vector3d& center) {
    const ObstacleClearance c = posed_[i] ? Query(i, p, centers_[i], impl_->poses[i])
                                          : ClearanceToAtCenter(i, p, center);
    InsertRanked(c, rank_, k, all, num_all);
    if (moving && obstacles[i].dynamic) InsertRanked(c, rank_, k, moving, num_moving);
  };
  // Depth first, the nearer child first; at a leaf each obstacle's bound is made tighter only
  // while it can still matter (sweep or cheap, then analytic, then exact), as CulledNearestK.
  struct Pending {
    double bound;
    int node;
  };
  for (int tree_index = 0; tree_index < (static_only ? 1 : 2); ++tree_index) {
    const AabbTree& tree = *trees[tree_index];
    if (tree.empty()) continue;
    const bool dynamic = tree_index == 1;
    const auto& nodes = tree.nodes();
    const auto node_bound = [&](int node) {
      return SignedDistanceToBox(nodes[node].lo, nodes[node].hi, p) - node_reach;
    };
    Pending stack[AabbTree::kMaxDepth];
    int top = 0;
    stack[top++] = {node_bound(0), 0};
    while (top > 0) {
      const Pending pending = stack[--top];
      if (pending.bound > limit(dynamic)) continue;
      const AabbTree::Node& node = nodes[pending.node];
      if (node.count == 0) {
        Pending near{node_bound(node.begin), node.begin};
        Pending far{node_bound(node.begin + 1), node.begin + 1};
        if (far.bound < near.bound) std::swap(near, far);
        const double now = limit(dynamic);
        if (!(far.bound > now)) stack[top++] = far;
        if (!(near.bound > now)) stack[top++] = near;
        continue;
      }
      for (int item = node.begin; item < node.begin + node.count; ++item) {
        const int i = tree.items()[item];
        if (rank_[i] < 0) continue;  // not in this episode
        const bool sphere = geometry.shape[i].type == ShapeType::kSphere;
        if (posed_[i]) {
          const Eigen::Vector3d d = p - centers_[i];
          if (ShapeDistanceLowerBound(geometry, i, d) - reach > limit(dynamic)) continue;
          if (!sphere && ShapeSignedDistance(geometry, i, d) - reach > limit(dynamic)) continue;
          exact(i, centers_[i]);
          continue;
        }
        if (SweepDistanceLowerBound(geometry, i, p, 0.0) - reach > limit(dynamic)) continue;
        const Eigen::Vector3d center = trajectories_[i].Position(t);
        if (ShapeSignedDistance(geometry, i, p - center) - reach > limit(dynamic)) continue;
        exact(i, center);
      }
    }
  }
}

void World::ForEachWithin(const Eigen::Vector3d& p, double range_m, double extrapolation_s,
                          ObstacleVisitor visit, bool static_only) const {
  const auto& obstacles = scenario_->obstacles();
  if (!UsesIndex(active_.size())) {
    for (int i : active_) {
      if (static_only && obstacles[i].dynamic) continue;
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
  if (!static_only) geometry.dynamic_tree->VisitNear(p, dynamic_reach, take);
  std::sort(ranks.begin(), ranks.end());
  for (int rank : ranks) {
    if (!visit(active_[rank])) return;
  }
}

void World::CandidatesNear(const Eigen::Vector3d& p, double range_m, double extrapolation_s,
                           std::vector<int>* out, bool static_only) const {
  out->clear();
  ForEachWithin(
      p, range_m, extrapolation_s,
      [out](int i) {
        out->push_back(i);
        return true;
      },
      static_only);
}

void World::ForEachOnRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                         double max_range_m, bool static_only, ObstacleVisitor visit) const {
  const auto& obstacles = scenario_->obstacles();
  if (!UsesIndex(active_.size())) {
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
  if (!UsesIndex(scenario_->num_static())) {
    for (int i = 0; i < scenario_->num_static(); ++i) {
      if (!visit(i)) return;
    }
    return;
  }
  impl_->geometry->static_tree->VisitNear(p, range_m + uav_radius_ + 2 * kBoundSlackM, visit);
}

void World::ForEachStaticNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     double range_m, ObstacleVisitor visit) const {
  if (!UsesIndex(scenario_->num_static())) {
    for (int i = 0; i < scenario_->num_static(); ++i) {
      if (!visit(i)) return;
    }
    return;
  }
  impl_->geometry->static_tree->VisitNearSegment(a, b, range_m + uav_radius_ + 2 * kBoundSlackM,
                                                 visit);
}

}  // namespace uavnav::geometry
