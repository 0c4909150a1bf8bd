#include "uavnav/planning/grid_route.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/world.h"

namespace uavnav::planning {

void GridRouteConfig::Validate(const std::string& source) const {
  const auto fail = [&](const char* field, const std::string& what, double value) {
    throw geometry::ConfigError(source, field, what + ", got " + std::to_string(value));
  };
  if (!std::isfinite(resolution_m) || !(resolution_m > 0)) {
    fail("resolution_m", "must be a finite number > 0", resolution_m);
  }
  if (!std::isfinite(safety_distance_m) || safety_distance_m < 0) {
    fail("safety_distance_m", "must be a finite number >= 0", safety_distance_m);
  }
  if (!std::isfinite(preferred_clearance_m) || preferred_clearance_m < safety_distance_m) {
    fail("preferred_clearance_m", "must be finite and >= safety_distance_m", preferred_clearance_m);
  }
  if (!std::isfinite(clearance_weight) || clearance_weight < 0) {
    fail("clearance_weight", "must be a finite number >= 0", clearance_weight);
  }
  if (!std::isfinite(heuristic_weight) || heuristic_weight < 1) {
    fail("heuristic_weight", "must be a finite number >= 1", heuristic_weight);
  }
  if (!std::isfinite(uav_radius_m) || uav_radius_m < 0) {
    fail("uav_radius_m", "must be a finite number >= 0", uav_radius_m);
  }
  if (max_expansions <= 0)
    fail("max_expansions", "must be > 0", static_cast<double>(max_expansions));
  if (greedier_retries < 0) fail("greedier_retries", "must be >= 0", greedier_retries);
}

namespace {

// Cell offsets from the start in 21 bits each.
constexpr int kBits = 21;
constexpr int64_t kOffset = int64_t{1} << (kBits - 1);

int64_t Key(const Eigen::Vector3i& c) {
  return ((c.x() + kOffset) << (2 * kBits)) | ((c.y() + kOffset) << kBits) | (c.z() + kOffset);
}

// Cell key -> node: open addressing with linear probing (keys are >= 0; -1 marks a free slot),
// at most half full. One probe is usually one cache line, where std::unordered_map walks a
// bucket's list: the search's hottest lookup (26 a cell expanded).
class CellIndex {
 public:
  CellIndex() : keys_(kInitial, kFree), nodes_(kInitial) {}

  // The node stored for key, or `next` stored for it (then *inserted).
  int32_t FindOrInsert(int64_t key, int32_t next, bool* inserted) {
    if (2 * (size_ + 1) > keys_.size()) Grow();
    size_t slot = Slot(key);
    while (keys_[slot] != kFree) {
      if (keys_[slot] == key) {
        *inserted = false;
        return nodes_[slot];
      }
      slot = (slot + 1) & (keys_.size() - 1);
    }
    keys_[slot] = key;
    nodes_[slot] = next;
    ++size_;
    *inserted = true;
    return next;
  }

 private:
  static constexpr size_t kInitial = size_t{1} << 12;
  static constexpr int64_t kFree = -1;
  size_t Slot(int64_t key) const {
    // Fibonacci hashing: the product's high bits, as many as the table has slots.
    const uint64_t h = static_cast<uint64_t>(key) * 0x9E3779B97F4A7C15ull;
    return static_cast<size_t>(h >> (64 - shift_));
  }
  void Grow() {
    std::vector<int64_t> keys(keys_.size() * 2, kFree);
    std::vector<int32_t> nodes(keys.size());
    keys_.swap(keys);
    nodes_.swap(nodes);
    ++shift_;
    for (size_t i = 0; i < keys.size(); ++i) {
      if (keys[i] == kFree) continue;
      size_t slot = Slot(keys[i]);
      while (keys_[slot] != kFree) slot = (slot + 1) & (keys_.size() - 1);
      keys_[slot] = keys[i];
      nodes_[slot] = nodes[i];
    }
  }

  std::vector<int64_t> keys_;
  std::vector<int32_t> nodes_;
  size_t size_ = 0;
  int shift_ = 12;
};

struct Node {
  Eigen::Vector3i cell;
  double g = std::numeric_limits<double>::infinity();
  float clearance = -std::numeric_limits<float>::infinity();  // exact, or a lower bound
  int32_t parent = -1;
  bool exact = false;
  bool closed = false;
};

struct Open {
  int64_t f;    // g + the heuristic, in micrometres: equal-cost orders of the same moves tie
  double tie;   // g + the straight distance to the goal (the straight heuristic's order)
  double g;
  int32_t node;
  // std::priority_queue pops the largest: the smallest f, then the smallest tie, then the
  // largest g, then the oldest.
  bool operator<(const Open& o) const {
    if (f != o.f) return f > o.f;
    if (tie != o.tie) return tie > o.tie;
    if (g != o.g) return g < o.g;
    return node > o.node;
  }
};

// The 26 neighbour offsets with their lengths in cells.
struct Move {
  Eigen::Vector3i step;
  double length;
};
std::array<Move, 26> Moves() {
  std::array<Move, 26> moves{};
  int n = 0;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        if (dx == 0 && dy == 0 && dz == 0) continue;
        moves[n++] = {Eigen::Vector3i(dx, dy, dz), std::sqrt(double(dx * dx + dy * dy + dz * dz))};
      }
    }
  }
  return moves;
}

class Search {
 public:
  Search(const geometry::World& world, const GridRouteConfig& config,
         const std::vector<SphereObstacle>& avoid, const Eigen::Vector3d& start,
         const Eigen::Vector3d& goal, const Eigen::Vector3d& low, const Eigen::Vector3d& high)
      : world_(world),
        config_(config),
        avoid_(avoid),
        start_(start),
        goal_(goal),
        low_(low),
        high_(high) {}

  GridRoute Run() {
    GridRoute route;
    const double r = config_.resolution_m;
    start_clearance_ = Query(start_);
    goal_clearance_ = Query(goal_);
    // A goal nearer than the safety distance is reached at its own clearance.
    const double goal_required = std::min(config_.safety_distance_m, goal_clearance_);
    const int32_t first = NodeAt(Eigen::Vector3i::Zero());
    nodes_[first].g = 0;
    nodes_[first].clearance = static_cast<float>(start_clearance_);
    nodes_[first].exact = true;
    open_.push(Entry(0.0, start_, first));
    static const std::array<Move, 26> moves = Moves();
    int32_t last = -1;
    while (!open_.empty() && route.expansions < config_.max_expansions) {
      const Open top = open_.top();
      open_.pop();
      if (nodes_[top.node].closed || top.g > nodes_[top.node].g) continue;
      nodes_[top.node].closed = true;
      ++route.expansions;
      // Copies: NodeAt below may grow nodes_.
      const Eigen::Vector3i u_cell = nodes_[top.node].cell;
      const double cu = nodes_[top.node].clearance;
      const Eigen::Vector3d pu = Position(u_cell);
      // Below the safety distance (a start too near, the cells leaving it): no move loses
      // clearance, and every cell gains some until the safety distance is reached.
      const bool escaping = cu < config_.safety_distance_m;
      const double u_required = escaping ? cu - 1e-6 : config_.safety_distance_m;  // (float cu)
      const double to_goal = (goal_ - pu).norm();
      if (to_goal <= r * std::sqrt(3.0) + 1e-9 &&
          (!config_.monotone_altitude || goal_.z() >= pu.z() - 1e-9) &&
          MoveClear(pu, cu, goal_, goal_clearance_, std::min(u_required, goal_required))) {
        last = top.node;
        break;
      }
      for (const Move& move : moves) {
        if (config_.monotone_altitude && move.step.z() < 0) continue;
        const Eigen::Vector3i cell = u_cell + move.step;
        const Eigen::Vector3d pv = Position(cell);
        if ((pv.array() < low_.array()).any() || (pv.array() > high_.array()).any()) continue;
        const double length = move.length * r;
        const int32_t v = NodeAt(cell);
        if (nodes_[v].closed) continue;
        const double cv = CellClearance(&nodes_[v], cu - length);
        if (cv < config_.safety_distance_m && !(escaping && cv > cu)) continue;
        if (!MoveClear(pu, cu, pv, cv, u_required)) continue;
        const double g = top.g + length * (1 + Penalty(std::min(cu, cv)));
        if (g < nodes_[v].g) {
          nodes_[v].g = g;
          nodes_[v].parent = top.node;
          open_.push(Entry(g, pv, v));
        }
      }
    }
    route.clearance_queries = queries_;
    if (last < 0) return route;
    // Cells back to the start, then the goal; waypoints where the direction changes.
    Path points;
    for (int32_t n = last; n >= 0; n = nodes_[n].parent) points.push_back(Position(nodes_[n].cell));
    std::reverse(points.begin(), points.end());
    points.front() = start_;
    if ((goal_ - points.back()).norm() > 1e-9) points.push_back(goal_);
    points.back() = goal_;
    if (points.size() == 1) points.push_back(goal_);
    route.waypoints.push_back(points.front());
    for (size_t i = 1; i + 1 < points.size(); ++i) {
      const Eigen::Vector3d in = (points[i] - route.waypoints.back()).normalized();
      const Eigen::Vector3d out = (points[i + 1] - points[i]).normalized();
      if (in.cross(out).norm() > 1e-9 || in.dot(out) < 0) route.waypoints.push_back(points[i]);
    }
    route.waypoints.push_back(points.back());
    return route;
  }

 private:
  Eigen::Vector3d Position(const Eigen::Vector3i& cell) const {
    return start_ + config_.resolution_m * cell.cast<double>();
  }
  // The lattice's own length to the goal (what 26-connected moves cost at the least: diagonal
  // moves over the two smaller offsets, then straight), which the straight distance underrates
  // by up to 8 % (offset (2, 1, 0): 2.41 against 2.24) — enough to flood a kilometre map
  // ellipsoid-wide below the route's cost.
  double Heuristic(const Eigen::Vector3d& p) const {
    if (config_.straight_heuristic) return config_.heuristic_weight * (goal_ - p).norm();
    std::array<double, 3> d = {std::abs(goal_.x() - p.x()), std::abs(goal_.y() - p.y()),
                               std::abs(goal_.z() - p.z())};
    std::sort(d.begin(), d.end());  // d[0] <= d[1] <= d[2]
    static const double kSqrt2 = std::sqrt(2.0), kSqrt3 = std::sqrt(3.0);
    return config_.heuristic_weight *
           (kSqrt3 * d[0] + kSqrt2 * (d[1] - d[0]) + (d[2] - d[1]));
  }
  Open Entry(double g, const Eigen::Vector3d& p, int32_t node) const {
    return {std::llround(1e6 * (g + Heuristic(p))), g + (goal_ - p).norm(), g, node};
  }
  double Query(const Eigen::Vector3d& p) {
    ++queries_;
    double clearance = world_.MinStaticClearance(p);
    for (const SphereObstacle& sphere : avoid_) {
      clearance =
          std::min(clearance, (p - sphere.center).norm() - sphere.radius_m - config_.uav_radius_m);
    }
    return clearance;
  }
  double Penalty(double clearance) const {
    const double band = config_.preferred_clearance_m - config_.safety_distance_m;
    if (!(band > 0) || clearance >= config_.preferred_clearance_m) return 0.0;
    const double x = (config_.preferred_clearance_m - clearance) / band;
    return config_.clearance_weight * x * x;
  }
  int32_t NodeAt(const Eigen::Vector3i& cell) {
    bool inserted = false;
    const int32_t node =
        index_.FindOrInsert(Key(cell), static_cast<int32_t>(nodes_.size()), &inserted);
    if (inserted) {
      nodes_.emplace_back();
      nodes_.back().cell = cell;
    }
    return node;
  }
  // A cell's clearance: the bound from a neighbour when it reaches the preferred clearance (then
  // nothing nearer matters to the cost), else the query.
  double CellClearance(Node* node, double bound) {
    if (node->exact) return node->clearance;
    node->clearance = std::max(node->clearance, static_cast<float>(bound));
    if (node->clearance >= config_.preferred_clearance_m) return node->clearance;
    node->clearance = static_cast<float>(Query(Position(node->cell)));
    node->exact = true;
    return node->clearance;
  }
  // The least clearance along a–b (ends ca, cb) is at least `required`: by the 1-Lipschitz bound
  // from the ends, else from the ends and the midpoint.
  bool MoveClear(const Eigen::Vector3d& a, double ca, const Eigen::Vector3d& b, double cb,
                 double required) {
    const double length = (b - a).norm();
    if ((ca + cb - length) / 2 >= required) return true;
    const double cm = Query((a + b) / 2);
    return std::min(ca + cm, cm + cb) / 2 - length / 4 >= required;
  }

  const geometry::World& world_;
  const GridRouteConfig& config_;
  const std::vector<SphereObstacle>& avoid_;
  const Eigen::Vector3d start_, goal_, low_, high_;
  double start_clearance_ = 0, goal_clearance_ = 0;
  std::vector<Node> nodes_;
  CellIndex index_;
  std::priority_queue<Open> open_;
  int64_t queries_ = 0;
};

}  // namespace

GridRoutePlanner::GridRoutePlanner(std::shared_ptr<const geometry::Scenario> scenario,
                                   GridRouteConfig config)
    : scenario_(std::move(scenario)), config_(std::move(config)) {
  if (!scenario_) throw geometry::ConfigError("GridRoutePlanner", "scenario", "must not be null");
  config_.Validate();
  world_ = std::make_shared<const geometry::World>(scenario_, config_.uav_radius_m);
}

GridRoutePlanner GridRoutePlanner::WithConfig(GridRouteConfig config) const {
  if (config.uav_radius_m != config_.uav_radius_m) return GridRoutePlanner(scenario_, config);
  config.Validate();
  GridRoutePlanner planner(*this);
  planner.config_ = std::move(config);
  return planner;
}

GridRoutePlanner::~GridRoutePlanner() = default;
GridRoutePlanner::GridRoutePlanner(const GridRoutePlanner&) = default;
GridRoutePlanner::GridRoutePlanner(GridRoutePlanner&&) noexcept = default;
GridRoutePlanner& GridRoutePlanner::operator=(GridRoutePlanner&&) noexcept = default;

GridRoute GridRoutePlanner::Plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal,
                                 const std::vector<SphereObstacle>& avoid) const {
  if (!start.allFinite() || !goal.allFinite()) return {};
  Eigen::Vector3d low = scenario_->bounds_min();
  Eigen::Vector3d high = scenario_->bounds_max();
  low.z() = std::max(low.z(), scenario_->min_altitude());
  if (config_.monotone_altitude) {
    if (goal.z() < start.z() - 1e-9) return {};  // climbing only
    low.z() = std::max(low.z(), start.z() - 1e-9);
    high.z() = std::min(high.z(), goal.z() + 1e-9);
  }
  const double span = (high - low).maxCoeff() / config_.resolution_m + (goal - start).norm();
  if (!(span < static_cast<double>(kOffset) - 2)) return {};  // cells past the key's range
  GridRouteConfig config = config_;
  GridRoute route;
  for (int attempt = 0;; ++attempt) {
    const GridRoute found = Search(*world_, config, avoid, start, goal, low, high).Run();
    route.waypoints = found.waypoints;
    route.expansions += found.expansions;
    route.clearance_queries += found.clearance_queries;
    if (found.found() || found.expansions < config.max_expansions ||
        attempt == config.greedier_retries) {
      return route;
    }
    config.heuristic_weight *= 2;
  }
}

}  // namespace uavnav::planning
