// World's queries over many obstacles: every clearance, the smallest, the k nearest; the
// culled ones visit obstacles in ascending lower bound and stop where no bound can win.
#include <algorithm>
#include <limits>
#include <vector>

#include "uavnav/geometry/world.h"
#include "world_impl.h"

namespace uavnav::geometry {
namespace {

// An obstacle waiting for its exact clearance: its lower bound, its position in active(), and
// how the bound was made.
struct Candidate {
  double bound;
  int rank;
  Stage stage;
};

// Room for the usual obstacle counts on the stack; more spill to the heap (const queries
// stay thread-safe without shared scratch).
class CandidateBuffer {
 public:
  explicit CandidateBuffer(size_t n) {
    if (n > kStack) {
      heap_.resize(n);
      heap_centers_.resize(n);
    }
    data_ = n > kStack ? heap_.data() : stack_;
    centers_ = n > kStack ? heap_centers_.data() : stack_centers_;
  }
  Candidate* data() { return data_; }
  // Per rank: a moving obstacle's centre once evaluated.
  Eigen::Vector3d* centers() { return centers_; }

 private:
  static constexpr size_t kStack = 64;
  Candidate stack_[kStack];
  Eigen::Vector3d stack_centers_[kStack];
  std::vector<Candidate> heap_;
  std::vector<Eigen::Vector3d> heap_centers_;
  Candidate* data_;
  Eigen::Vector3d* centers_;
};

// Today's rule from the start: insertion in visiting order, ties keep the earlier one.
void InsertInOrder(const ObstacleClearance& c, int k, ObstacleClearance* out, int* n) {
  int pos = *n;
  while (pos > 0 && out[pos - 1].distance_m > c.distance_m) {
    if (pos < k) out[pos] = out[pos - 1];
    --pos;
  }
  if (pos < k) out[pos] = c;
  if (*n < k) ++*n;
}

}  // namespace

double World::ClearanceLowerBound(int i, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& center) const {
  return ShapeDistanceLowerBound(*impl_->geometry, i, p - center) - uav_radius_ - kBoundSlackM;
}

double World::TightClearanceLowerBound(int i, const Eigen::Vector3d& p,
                                       const Eigen::Vector3d& center) const {
  return ShapeSignedDistance(*impl_->geometry, i, p - center) - uav_radius_ - kBoundSlackM;
}

double World::ClearanceUpperBound(int i, const Eigen::Vector3d& p,
                                  const Eigen::Vector3d& center) const {
  return (p - center).norm() - impl_->geometry->inner_radius_m.at(i) - uav_radius_ + kBoundSlackM;
}

double World::SweepLowerBound(int i, const Eigen::Vector3d& p, double extrapolation_s) const {
  const ObstacleGeometry& g = *impl_->geometry;
  const double distance = posed_.at(i) ? ShapeDistanceLowerBound(g, i, p - centers_[i])
                                       : SweepDistanceLowerBound(g, i, p, extrapolation_s * speed_scale_);
  return distance - uav_radius_ - kBoundSlackM;
}

void World::Clearances(const Eigen::Vector3d& p, std::vector<ObstacleClearance>* out) const {
  out->resize(active_.size());
  for (size_t k = 0; k < active_.size(); ++k) (*out)[k] = ClearanceTo(active_[k], p);
}

double World::MinClearance(const Eigen::Vector3d& p) const {
  if (exhaustive_) {
    double best = kInf;
    for (int i : active_) best = std::min(best, ClearanceTo(i, p).distance_m);
    return best;
  }
  ObstacleClearance nearest;
  return NearestK(p, 1, &nearest) > 0 ? nearest.distance_m : kInf;
}

double World::MinClearanceAt(const Eigen::Vector3d& p, double t) const {
  if (exhaustive_) {
    double best = kInf;
    for (int i : active_) best = std::min(best, ClearanceToAt(i, p, t).distance_m);
    return best;
  }
  ObstacleClearance nearest;
  int n = 0;
  if (UsesIndex(active_.size())) {
    IndexedNearestK(p, t, 1, false, &nearest, &n, nullptr, nullptr);
  } else {
    CulledNearestK(p, t, 1, &nearest, &n, nullptr, nullptr);
  }
  return n > 0 ? nearest.distance_m : kInf;
}

int World::NearestK(const Eigen::Vector3d& p, int k, ObstacleClearance* out) const {
  int n = 0;
  if (k <= 0) return 0;
  if (exhaustive_) {
    for (int i : active_) InsertInOrder(ClearanceTo(i, p), k, out, &n);
    return n;
  }
  if (UsesIndex(active_.size())) {
    IndexedNearestK(p, time_, k, false, out, &n, nullptr, nullptr);
  } else {
    CulledNearestK(p, time_, k, out, &n, nullptr, nullptr);
  }
  return n;
}

void World::NearestK(const Eigen::Vector3d& p, int k, ObstacleClearance* all, int* num_all,
                     ObstacleClearance* moving, int* num_moving) const {
  *num_all = 0;
  *num_moving = 0;
  if (k <= 0) return;
  if (exhaustive_) {
    const auto& obstacles = scenario_->obstacles();
    for (int i : active_) {
      const ObstacleClearance c = ClearanceTo(i, p);
      InsertInOrder(c, k, all, num_all);
      if (obstacles[i].dynamic) InsertInOrder(c, k, moving, num_moving);
    }
    return;
  }
  if (UsesIndex(active_.size())) {
    IndexedNearestK(p, time_, k, false, all, num_all, moving, num_moving);
  } else {
    CulledNearestK(p, time_, k, all, num_all, moving, num_moving);
  }
}

void World::CulledNearestK(const Eigen::Vector3d& p, double t, int k, ObstacleClearance* all,
                           int* num_all, ObstacleClearance* moving, int* num_moving) const {
  const auto& obstacles = scenario_->obstacles();
  const ObstacleGeometry& geometry = *impl_->geometry;
  const double reach = uav_radius_ + kBoundSlackM;
  const size_t n = active_.size();
  CandidateBuffer buffer(n);
  Candidate* pool = buffer.data();
  Eigen::Vector3d* centers = buffer.centers();
  for (size_t r = 0; r < n; ++r) {
    const int i = active_[r];
    // A moving obstacle is somewhere in its sweep sphere: a bound without its trajectory. A
    // sphere's cheap bound is already its analytic distance.
    const Stage stage = !posed_[i] ? Stage::kSweep
                        : geometry.shape[i].type == ShapeType::kSphere ? Stage::kTight
                                                                        : Stage::kCheap;
    if (posed_[i]) {
      centers[r] = centers_[i];
      pool[r] = {ShapeDistanceLowerBound(geometry, i, p - centers_[i]) - reach,
                 static_cast<int>(r), stage};
    } else {
      pool[r] = {SweepDistanceLowerBound(geometry, i, p, 0.0) - reach, static_cast<int>(r), stage};
    }
  }
  // Best first: take the smallest bound left. An obstacle is needed while its bound does not
  // exceed the k-th clearance found so far of a list it could enter; the bounds taken ascend,
  // so once neither list can take one, none can. A loose bound is made tight (and put back)
  // before the exact clearance is computed.
  size_t left = n;
  while (left > 0) {
    size_t best = 0;
    for (size_t r = 1; r < left; ++r) {
      if (pool[r].bound < pool[best].bound) best = r;
    }
    Candidate& c = pool[best];
    const int i = active_[c.rank];
    const bool for_all = !(c.bound > KthDistance(all, *num_all, k));
    const bool for_moving = moving && !(c.bound > KthDistance(moving, *num_moving, k));
    if (!for_all && !for_moving) break;
    if (!for_all && !obstacles[i].dynamic) {
      c = pool[--left];
      continue;
    }
    if (c.stage != Stage::kTight) {
      if (c.stage == Stage::kSweep) centers[c.rank] = trajectories_[i].Position(t);
      c.bound = ShapeSignedDistance(geometry, i, p - centers[c.rank]) - reach;
      c.stage = Stage::kTight;
      continue;
    }
    const int rank = c.rank;
    c = pool[--left];
    const ObstacleClearance exact = posed_[i] ? Query(i, p, centers_[i], impl_->poses[i])
                                              : ClearanceToAtCenter(i, p, centers[rank]);
    InsertRanked(exact, rank_, k, all, num_all);
    if (moving && obstacles[i].dynamic) InsertRanked(exact, rank_, k, moving, num_moving);
  }
}

}  // namespace uavnav::geometry
