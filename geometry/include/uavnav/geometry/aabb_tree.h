#pragma once
/**
 * @file
 * A static bounding-volume hierarchy over axis-aligned boxes: the spatial index behind World's
 * queries, RayScene's casts and the planners' clearance checks (DESIGN §15).
 */

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace uavnav::geometry {

/** An axis-aligned box [lo, hi], world frame, metres. */
struct Aabb {
  /** Lower corner. */
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  /** Upper corner (≥ lo on every axis). */
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
};

/**
 * Signed distance from p to the box [lo, hi], metres: the Euclidean distance outside, minus the
 * depth to the nearest face inside. For any convex set inside the box it is a lower bound on the
 * set's signed distance.
 */
inline double SignedDistanceToBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                                  const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = (lo - p).cwiseMax(p - hi);  // > 0 on the axes where p is outside
  return q.cwiseMax(0.0).norm() + std::min(q.maxCoeff(), 0.0);
}

/**
 * A lower bound on the distance from every point of the segment a–b to the box [lo, hi],
 * metres: the distance between the box and the segment's own bounding box (0 when they meet).
 */
inline double SegmentToBoxLowerBound(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                     const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const Eigen::Vector3d gap = (lo - a.cwiseMax(b)).cwiseMax(a.cwiseMin(b) - hi).cwiseMax(0.0);
  return gap.norm();
}

/**
 * The parameter t ≥ 0 at which the ray origin + t·direction enters the box [lo, hi] (0 when the
 * origin is inside or on it), +inf when it misses; inv_direction holds 1/direction per axis
 * (±inf where a component is 0). The slab method, with a touching ray counted as a hit.
 */
inline double RayEntersBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                           const Eigen::Vector3d& origin, const Eigen::Vector3d& inv_direction) {
  double t_near = 0.0;
  double t_far = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    if (std::isinf(inv_direction[i])) {
      if (origin[i] < lo[i] || origin[i] > hi[i]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double t1 = (lo[i] - origin[i]) * inv_direction[i];
    double t2 = (hi[i] - origin[i]) * inv_direction[i];
    if (t1 > t2) std::swap(t1, t2);
    t_near = std::max(t_near, t1);
    t_far = std::min(t_far, t2);
  }
  return t_near <= t_far ? t_near : std::numeric_limits<double>::infinity();
}

/**
 * A static bounding-volume hierarchy over axis-aligned boxes, each with an integer id: built
 * once (a median split of the box centres along the widest axis of their spread, at most
 * kLeafSize boxes a leaf, depth ⌈log2(n / kLeafSize)⌉ + 1), then read by queries that visit the
 * ids of the boxes that can matter. Nodes are stored parent before children, the two children of
 * an inner node side by side. Immutable after construction: const methods are thread-safe.
 *
 * The visiting queries are templates over a callable `bool visit(int id)` (false stops the
 * query); they visit in tree order, which is deterministic but not ascending. Comparisons are
 * strict: a box at exactly the range is visited (callers add their own rounding slack).
 */
class AabbTree {
 public:
  /** At most this many boxes in a leaf. */
  static constexpr int kLeafSize = 4;
  /**
   * Room a depth-first traversal's stack needs: it holds at most depth + 1 nodes, and a median
   * split keeps the depth at ⌈log2(n / kLeafSize)⌉ + 1, far below this for any int-indexed set.
   */
  static constexpr int kMaxDepth = 72;

  /** One node: the union of its boxes, and where its children or items are. */
  struct Node {
    /** Lower corner of the union of the node's boxes. */
    Eigen::Vector3d lo;
    /** Upper corner. */
    Eigen::Vector3d hi;
    /** A leaf's first item (items()[begin, begin + count)); an inner node's first child. */
    int begin = 0;
    /** Number of items of a leaf; 0 for an inner node (children begin and begin + 1). */
    int count = 0;
  };

  /** An empty tree: every query visits nothing. */
  AabbTree() = default;
  /**
   * Builds the hierarchy over boxes[k], with id ids[k].
   * @throws std::invalid_argument when the sizes differ or a box is not finite or has lo > hi
   *   on an axis.
   */
  AabbTree(const std::vector<Aabb>& boxes, const std::vector<int>& ids);

  /** True when it holds no box. */
  bool empty() const { return nodes_.empty(); }
  /** Number of boxes. */
  int size() const { return static_cast<int>(items_.size()); }
  /** The nodes, root first (empty for an empty tree). */
  const std::vector<Node>& nodes() const { return nodes_; }
  /** The ids in leaf order. */
  const std::vector<int>& items() const { return items_; }
  /** The box of the k-th item (in leaf order). */
  const Aabb& item_box(int k) const { return item_boxes_[k]; }
  /** Heap memory held, bytes. */
  size_t memory_bytes() const {
    return nodes_.capacity() * sizeof(Node) + items_.capacity() * sizeof(int) +
           item_boxes_.capacity() * sizeof(Aabb);
  }

  /**
   * Visits the id of every box whose signed distance from p (SignedDistanceToBox) is ≤ range_m.
   * Returns false when visit stopped it.
   */
  template <class Visit>
  bool VisitNear(const Eigen::Vector3d& p, double range_m, Visit&& visit) const {
    return Traverse(
        [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
          return !(SignedDistanceToBox(lo, hi, p) > range_m);
        },
        visit);
  }

  /**
   * Visits the id of every box with SegmentToBoxLowerBound(a, b, box) ≤ range_m: every other
   * box is farther than range_m from every point of the segment a–b.
   */
  template <class Visit>
  bool VisitNearSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double range_m,
                        Visit&& visit) const {
    return Traverse(
        [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
          return !(SegmentToBoxLowerBound(a, b, lo, hi) > range_m);
        },
        visit);
  }

  /**
   * Visits the id of every box the ray origin + t·direction meets at some t ∈ [0, max_t]
   * (RayEntersBox ≤ max_t), inv_direction as RayEntersBox's.
   */
  template <class Visit>
  bool VisitAlongRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& inv_direction,
                     double max_t, Visit&& visit) const {
    return Traverse(
        [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
          return !(RayEntersBox(lo, hi, origin, inv_direction) > max_t);
        },
        visit);
  }

  /**
   * Visits every item of every node for which keep(lo, hi) holds, descending only into kept
   * nodes, and each kept leaf's items whose own box is kept: keep must hold for a node whenever
   * it holds for a box inside it. Returns false when visit stopped it.
   */
  template <class Keep, class Visit>
  bool Traverse(Keep&& keep, Visit&& visit) const {
    if (nodes_.empty()) return true;
    int stack[kMaxDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
      const Node& node = nodes_[stack[--top]];
      if (!keep(node.lo, node.hi)) continue;
      if (node.count == 0) {
        stack[top++] = node.begin + 1;
        stack[top++] = node.begin;
        continue;
      }
      for (int k = node.begin; k < node.begin + node.count; ++k) {
        if (keep(item_boxes_[k].lo, item_boxes_[k].hi) && !visit(items_[k])) return false;
      }
    }
    return true;
  }

 private:
  // Makes nodes_[self] over order[begin, end) and, below it, its subtree.
  void Build(int self, std::vector<int>* order, int begin, int end, const std::vector<Aabb>& boxes,
             const std::vector<int>& ids);

  std::vector<Node> nodes_;
  std::vector<int> items_;
  std::vector<Aabb> item_boxes_;
};

}  // namespace uavnav::geometry
