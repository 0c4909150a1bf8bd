#include "uavnav/geometry/aabb_tree.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>

namespace uavnav::geometry {

AabbTree::AabbTree(const std::vector<Aabb>& boxes, const std::vector<int>& ids) {
  if (boxes.size() != ids.size()) {
    throw std::invalid_argument("AabbTree: " + std::to_string(boxes.size()) + " boxes for " +
                                std::to_string(ids.size()) + " ids");
  }
  for (size_t k = 0; k < boxes.size(); ++k) {
    const Aabb& b = boxes[k];
    if (!b.lo.allFinite() || !b.hi.allFinite() || (b.lo.array() > b.hi.array()).any()) {
      throw std::invalid_argument("AabbTree: box " + std::to_string(k) +
                                  " must be finite with lo <= hi");
    }
  }
  if (boxes.empty()) return;
  std::vector<int> order(boxes.size());
  std::iota(order.begin(), order.end(), 0);
  nodes_.reserve(2 * (boxes.size() / kLeafSize + 1));
  items_.reserve(boxes.size());
  item_boxes_.reserve(boxes.size());
  nodes_.emplace_back();
  Build(0, &order, 0, static_cast<int>(order.size()), boxes, ids);
  nodes_.shrink_to_fit();
}

void AabbTree::Build(int self, std::vector<int>* order, int begin, int end,
                     const std::vector<Aabb>& boxes, const std::vector<int>& ids) {
  std::vector<int>& o = *order;
  Eigen::Vector3d lo = boxes[o[begin]].lo, hi = boxes[o[begin]].hi;
  Eigen::Vector3d centre_lo = lo + hi, centre_hi = centre_lo;  // twice the centres: exact
  for (int k = begin + 1; k < end; ++k) {
    const Aabb& b = boxes[o[k]];
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
    centre_lo = centre_lo.cwiseMin(b.lo + b.hi);
    centre_hi = centre_hi.cwiseMax(b.lo + b.hi);
  }
  nodes_[self].lo = lo;
  nodes_[self].hi = hi;
  if (end - begin <= kLeafSize) {
    nodes_[self].begin = static_cast<int>(items_.size());
    nodes_[self].count = end - begin;
    for (int k = begin; k < end; ++k) {
      items_.push_back(ids[o[k]]);
      item_boxes_.push_back(boxes[o[k]]);
    }
    return;
  }
  int axis = 0;
  (centre_hi - centre_lo).maxCoeff(&axis);
  const int mid = begin + (end - begin) / 2;
  // Ties broken by position in the input: the same tree on every platform.
  std::nth_element(o.begin() + begin, o.begin() + mid, o.begin() + end, [&](int a, int b) {
    const double ca = boxes[a].lo[axis] + boxes[a].hi[axis];
    const double cb = boxes[b].lo[axis] + boxes[b].hi[axis];
    return ca < cb || (ca == cb && a < b);
  });
  const int child = static_cast<int>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  nodes_[self].begin = child;
  nodes_[self].count = 0;
  Build(child, order, begin, mid, boxes, ids);
  Build(child + 1, order, mid, end, boxes, ids);
}

}  // namespace uavnav::geometry
