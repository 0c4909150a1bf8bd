#include "uavnav/geometry/world.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <utility>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/distance.h>

#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/triangle_mesh.h"
#include "world_impl.h"

namespace uavnav::geometry {
namespace {

std::shared_ptr<const fcl::CollisionGeometryd> MakeGeometry(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kSphere:
      return std::make_shared<fcl::Sphered>(shape.radius_m);
    case ShapeType::kBox:
      return std::make_shared<fcl::Boxd>(shape.box_size_m);
    case ShapeType::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.radius_m, shape.height_m);
    case ShapeType::kMesh:
    case ShapeType::kBoxSet:
      return nullptr;  // answered by triangle_mesh.h's and box_set.h's closed forms (Query)
  }
  return nullptr;
}

double InnerRadius(const Shape& shape) {
  switch (shape.type) {
    case ShapeType::kSphere:
      return shape.radius_m;
    case ShapeType::kBox:
      return 0.5 * shape.box_size_m.minCoeff();
    case ShapeType::kCylinder:
      return std::min(shape.radius_m, 0.5 * shape.height_m);
    case ShapeType::kMesh:
      // No sphere lies inside a surface; the upper bound |p − c| + (c to surface) holds with
      // this negative radius (ClearanceUpperBound).
      return shape.mesh ? -shape.mesh->origin_to_surface_m : 0.0;
    case ShapeType::kBoxSet:
      return shape.boxes ? -shape.boxes->origin_to_surface_m : 0.0;
  }
  return 0.0;
}

// The spatial index's boxes: a posed obstacle's world-frame box, a moving one's sweep sphere
// grown by its bounding radius (every place the shape can be).
void BuildIndexes(const Scenario& scenario, ObstacleGeometry* g) {
  std::vector<Aabb> boxes[2];
  std::vector<int> ids[2];
  for (size_t i = 0; i < scenario.obstacles().size(); ++i) {
    const Obstacle& obstacle = scenario.obstacles()[i];
    Aabb box;
    if (obstacle.trajectory.is_dynamic()) {
      const double reach = g->sweep_radius_m[i] + g->outer_radius_m[i];
      box.lo = g->sweep_center_m[i].array() - reach;
      box.hi = g->sweep_center_m[i].array() + reach;
    } else {
      const Eigen::Vector3d center = obstacle.trajectory.Position(0.0);
      box.lo = center - g->half_extents_m[i];
      box.hi = center + g->half_extents_m[i];
    }
    const int tree = obstacle.dynamic ? 1 : 0;
    boxes[tree].push_back(box);
    ids[tree].push_back(static_cast<int>(i));
  }
  g->static_tree = std::make_shared<const AabbTree>(boxes[0], ids[0]);
  g->dynamic_tree = std::make_shared<const AabbTree>(boxes[1], ids[1]);
}

std::shared_ptr<const ObstacleGeometry> BuildObstacleGeometry(const Scenario& scenario) {
  auto g = std::make_shared<ObstacleGeometry>();
  for (const Obstacle& obstacle : scenario.obstacles()) {
    g->shapes.push_back(MakeGeometry(obstacle.shape));
    g->outer_radius_m.push_back(obstacle.shape.BoundingRadius());
    g->inner_radius_m.push_back(InnerRadius(obstacle.shape));
    g->half_extents_m.push_back(obstacle.shape.WorldHalfExtents(obstacle.rotation));
    g->sweep_center_m.push_back(obstacle.trajectory.SweepCenter());
    g->sweep_radius_m.push_back(obstacle.trajectory.SweepRadius());
    g->speed_bound_mps.push_back(obstacle.trajectory.SpeedBound());
    const Eigen::Vector3d& e = g->half_extents_m.back();
    const double outer = g->outer_radius_m.back();
    g->cheap_bound.push_back(outer <= e.minCoeff() ? CheapBound::kSphere
                             : e.norm() <= outer   ? CheapBound::kBox
                                                   : CheapBound::kBoth);
    g->shape.push_back(obstacle.shape);
    g->to_local.push_back(obstacle.rotation.transpose());
  }
  BuildIndexes(scenario, g.get());
  return g;
}

fcl::Transform3d Pose(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& center) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.linear() = rotation;
  pose.translation() = center;
  return pose;
}

}  // namespace

std::shared_ptr<const ObstacleGeometry> SharedObstacleGeometry(
    const std::shared_ptr<const Scenario>& scenario) {
  // Weak entries: a scenario's geometry lives as long as a World uses it. An expired weak_ptr
  // keeps its control block, so a new scenario at a reused address never matches an old entry.
  struct Entry {
    std::weak_ptr<const Scenario> scenario;
    std::weak_ptr<const ObstacleGeometry> geometry;
  };
  static std::mutex* const mutex = new std::mutex;  // never destroyed: Worlds may outlive statics
  static std::vector<Entry>* const cache = new std::vector<Entry>;
  const std::lock_guard<std::mutex> lock(*mutex);
  std::shared_ptr<const ObstacleGeometry> found;
  for (size_t k = 0; k < cache->size();) {
    Entry& e = (*cache)[k];
    std::shared_ptr<const ObstacleGeometry> g = e.geometry.lock();
    if (!g || e.scenario.expired()) {
      e = std::move(cache->back());
      cache->pop_back();
      continue;
    }
    if (!e.scenario.owner_before(scenario) && !scenario.owner_before(e.scenario) &&
        e.scenario.lock().get() == scenario.get()) {
      found = std::move(g);
    }
    ++k;
  }
  if (found) return found;
  found = BuildObstacleGeometry(*scenario);
  cache->push_back(Entry{scenario, found});
  return found;
}

double SignedDistanceToShape(const Obstacle& obstacle, const Eigen::Vector3d& center,
                             const Eigen::Vector3d& p, Eigen::Vector3d* nearest_surface_point) {
  const Shape& shape = obstacle.shape;
  const Eigen::Vector3d q = obstacle.rotation.transpose() * (p - center);  // local frame
  Eigen::Vector3d nearest;
  double distance;
  switch (shape.type) {
    case ShapeType::kSphere: {
      const double r = q.norm();
      const Eigen::Vector3d dir = r > 0 ? Eigen::Vector3d(q / r) : Eigen::Vector3d::UnitZ();
      nearest = shape.radius_m * dir;
      distance = r - shape.radius_m;
      break;
    }
    case ShapeType::kBox: {
      const Eigen::Vector3d h = 0.5 * shape.box_size_m;
      const Eigen::Vector3d excess = q.cwiseAbs() - h;
      if ((excess.array() > 0).any()) {
        nearest = q.cwiseMax(-h).cwiseMin(h);
        distance = (q - nearest).norm();
      } else {
        // Inside: the nearest face is the one of largest (least negative) excess.
        int k;
        distance = excess.maxCoeff(&k);
        nearest = q;
        nearest[k] = std::copysign(h[k], q[k]);
      }
      break;
    }
    case ShapeType::kCylinder: {
      const double half = 0.5 * shape.height_m;
      const double rho = std::hypot(q.x(), q.y());
      const double radial = rho - shape.radius_m;
      const double axial = std::abs(q.z()) - half;
      const Eigen::Vector2d dir_xy =
          rho > 0 ? Eigen::Vector2d(q.x() / rho, q.y() / rho) : Eigen::Vector2d::UnitX();
      if (radial <= 0 && axial <= 0) {
        distance = std::max(radial, axial);
        nearest = q;
        if (radial > axial) {
          nearest.head<2>() = shape.radius_m * dir_xy;
        } else {
          nearest.z() = std::copysign(half, q.z());
        }
      } else {
        nearest.head<2>() = std::min(rho, shape.radius_m) * dir_xy;
        nearest.z() = std::clamp(q.z(), -half, half);
        distance = (q - nearest).norm();
      }
      break;
    }
    case ShapeType::kMesh:
      // A surface: the unsigned distance to the nearest triangle (triangle_mesh.h).
      distance = shape.mesh ? DistanceToMesh(*shape.mesh, q, &nearest)
                            : std::numeric_limits<double>::infinity();
      break;
    case ShapeType::kBoxSet:
      // A solid: the smallest of the boxes' signed distances (box_set.h).
      distance = shape.boxes ? SignedDistanceToBoxSet(*shape.boxes, q, &nearest)
                             : std::numeric_limits<double>::infinity();
      break;
    default:
      distance = std::numeric_limits<double>::quiet_NaN();
  }
  if (nearest_surface_point) *nearest_surface_point = center + obstacle.rotation * nearest;
  return distance;
}

World::World(std::shared_ptr<const Scenario> scenario, double uav_radius_m)
    : scenario_(std::move(scenario)), uav_radius_(uav_radius_m), impl_(std::make_unique<Impl>()) {
  if (!scenario_) throw ConfigError("World", "scenario", "must not be null");
  if (!std::isfinite(uav_radius_m) || uav_radius_m < 0) {
    throw ConfigError(scenario_->source(), "uav_radius",
                      "must be finite and >= 0, got " + std::to_string(uav_radius_m));
  }
  const auto& obstacles = scenario_->obstacles();
  for (const Obstacle& obstacle : obstacles) trajectories_.push_back(obstacle.trajectory);
  impl_->geometry = SharedObstacleGeometry(scenario_);
  impl_->uav = std::make_shared<fcl::Sphered>(uav_radius_);
  impl_->request.enable_nearest_points = true;
  impl_->poses.resize(obstacles.size());
  centers_.resize(obstacles.size());
  posed_.assign(obstacles.size(), 0);
  rank_.assign(obstacles.size(), -1);
  // Obstacles that never move are posed once (a phase does not move a static trajectory).
  for (size_t i = 0; i < obstacles.size(); ++i) {
    if (trajectories_[i].is_dynamic()) continue;
    centers_[i] = trajectories_[i].Position(0.0);
    impl_->poses[i] = Pose(obstacles[i].rotation, centers_[i]);
    posed_[i] = 1;
  }
  SetEpisode(AllObstaclesSample(*scenario_));
}

World::~World() = default;
World::World(const World& other)
    : scenario_(other.scenario_),
      uav_radius_(other.uav_radius_),
      time_(other.time_),
      exhaustive_(other.exhaustive_),
      indexed_(other.indexed_),
      speed_scale_(other.speed_scale_),
      max_speed_bound_(other.max_speed_bound_),
      active_(other.active_),
      rank_(other.rank_),
      posed_(other.posed_),
      trajectories_(other.trajectories_),
      centers_(other.centers_),
      impl_(std::make_unique<Impl>(*other.impl_)) {}
World& World::operator=(const World& other) {
  if (this != &other) *this = World(other);
  return *this;
}
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;

void World::SetEpisode(const EpisodeSample& sample) {
  const Scenario& s = *scenario_;
  if (sample.layout && sample.layout.get() != scenario_.get()) {
    throw ConfigError(s.source(), "episode sample",
                      "is for layout '" + sample.layout->name() +
                          "'; build the World on sample.layout");
  }
  if (static_cast<int>(sample.phase_s.size()) != s.num_dynamic()) {
    throw ConfigError(s.source(), "episode sample",
                      "has " + std::to_string(sample.phase_s.size()) + " phases for " +
                          std::to_string(s.num_dynamic()) + " dynamic obstacles");
  }
  active_.clear();
  for (int i = 0; i < s.num_static(); ++i) active_.push_back(i);
  for (int j : sample.active_dynamic) {
    if (j < 0 || j >= s.num_dynamic()) {
      throw ConfigError(s.source(), "episode sample", "dynamic index out of range: " + std::to_string(j));
    }
    active_.push_back(s.dynamic_index(j));
  }
  for (int j = 0; j < s.num_dynamic(); ++j) {
    const int i = s.dynamic_index(j);
    trajectories_[i] = s.obstacles()[i].trajectory.WithPhase(sample.phase_s[j]);
  }
  for (int i = 0; i < s.num_static(); ++i) trajectories_[i] = s.obstacles()[i].trajectory;
  std::fill(rank_.begin(), rank_.end(), -1);
  speed_scale_ = 1.0;
  max_speed_bound_ = 0.0;
  for (size_t k = 0; k < active_.size(); ++k) {
    rank_[active_[k]] = static_cast<int>(k);
    max_speed_bound_ = std::max(max_speed_bound_, impl_->geometry->speed_bound_mps[active_[k]]);
  }
  SetTime(0.0);
}

// Moving obstacles' centres are evaluated where a query needs them (the culled ones skip the
// trajectories of obstacles that cannot matter); the values are the same.
void World::SetTime(double t) { time_ = t; }

void World::SetObstacleSpeedScale(double scale) {
  if (!std::isfinite(scale) || !(scale > 0.0)) {
    throw ConfigError(scenario_->source(), "obstacle speed scale",
                      "must be a finite number > 0, got " + std::to_string(scale));
  }
  const Scenario& s = *scenario_;
  for (int j = 0; j < s.num_dynamic(); ++j) {
    const int i = s.dynamic_index(j);
    trajectories_[i] = trajectories_[i].WithSpeedScale(scale);
  }
  // The paths (and their sweep spheres) stay; the speeds, and so their bounds, scale.
  speed_scale_ *= scale;
  max_speed_bound_ *= scale;
  SetTime(time_);
}

Eigen::Vector3d World::ObstaclePosition(int i) const {
  return posed_.at(i) ? centers_[i] : trajectories_[i].Position(time_);
}

Eigen::Vector3d World::ObstacleVelocity(int i) const { return trajectories_.at(i).Velocity(time_); }

ObstacleClearance World::ClearanceToAtCenter(int i, const Eigen::Vector3d& p,
                                             const Eigen::Vector3d& center) const {
  return Query(i, p, center, Pose(scenario_->obstacles().at(i).rotation, center));
}

ObstacleClearance World::ClearanceTo(int i, const Eigen::Vector3d& p) const {
  if (!posed_.at(i)) return ClearanceToAt(i, p, time_);
  return Query(i, p, centers_[i], impl_->poses[i]);
}

ObstacleClearance World::Query(int i, const Eigen::Vector3d& p, const Eigen::Vector3d& center,
                               const Eigen::Isometry3d& pose) const {
  ObstacleClearance out;
  out.obstacle = i;
  if (!impl_->geometry->shapes[i]) {
    // A map chunk (mesh, boxes): the exact closed forms, less the UAV radius (negative when
    // they overlap).
    out.distance_m =
        SignedDistanceToShape(scenario_->obstacles()[i], center, p, &out.nearest_point) -
        uav_radius_;
    return out;
  }
  fcl::Transform3d uav_pose = fcl::Transform3d::Identity();
  uav_pose.translation() = p;
  fcl::DistanceResultd result;
  fcl::distance(impl_->geometry->shapes[i].get(), pose,
                impl_->uav.get(), uav_pose, impl_->request, result);
  if (result.min_distance > 0) {
    out.distance_m = result.min_distance;
    out.nearest_point = result.nearest_points[0];
  } else {
    // Overlap or exact touching: FCL gives -1 and no points; use the analytic depth.
    const Obstacle& obstacle = scenario_->obstacles()[i];
    out.distance_m = SignedDistanceToShape(obstacle, center, p, &out.nearest_point) - uav_radius_;
  }
  return out;
}

ObstacleClearance World::ClearanceToAt(int i, const Eigen::Vector3d& p, double t) const {
  return ClearanceToAtCenter(i, p, trajectories_.at(i).Position(t));
}

}  // namespace uavnav::geometry
