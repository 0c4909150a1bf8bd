// The layout generator's corridor draws and moving obstacles (internal::DrawMovingObstacles).
#include "layout_moving.h"

#include <algorithm>
#include <cmath>

#include "layout_constraints.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::geometry::internal {
namespace {

using core::FormatNumber;
using core::kDegToRad;

constexpr double kTwoPi = 6.283185307179586476925;

// One moving obstacle's shape and motion, every parameter uniform in its range; the angular
// speed set so that the peak speed is a uniform draw from kind.speed.
Obstacle DrawMotion(LayoutRng& rng, const LayoutSpec& spec, const TrajectoryKindSpec& kind,
                    const Corridor& corridor, double total_weight) {
  Obstacle o;
  o.dynamic = true;
  // Shape by weight.
  const double u = rng.Unit() * total_weight;
  double acc = 0.0;
  size_t pick = spec.dynamic_shapes.size() - 1;
  for (size_t i = 0; i < spec.dynamic_shapes.size(); ++i) {
    acc += spec.dynamic_shapes[i].weight;
    if (u < acc) {
      pick = i;
      break;
    }
  }
  o.shape = DrawShape(rng, spec.dynamic_shapes[pick].size);

  TrajectoryParams q;
  q.type = kind.type;
  q.center_m = corridor.Draw(rng, spec.corridor);
  q.angular_speed_radps = 1.0;
  auto plane = [&] {
    return kind.planes.empty() ? Plane::kXY : kind.planes[rng.Index(kind.planes.size())];
  };
  switch (kind.type) {
    case TrajectoryType::kCircular:
      q.radius_m = rng.Uniform(kind.radius_m);
      q.plane = plane();
      break;
    case TrajectoryType::kHelix:
      q.radius_m = rng.Uniform(kind.radius_m);
      q.vertical_amplitude_m = rng.Uniform(kind.vertical_amplitude_m);
      q.vertical_cycles = rng.Int(kind.vertical_cycles);
      break;
    case TrajectoryType::kLissajous:
      q.amplitude_m = rng.Box(kind.amplitude_m);
      for (int i = 0; i < 3; ++i) {
        q.multipliers[i] = rng.Int({1, kind.max_multiplier});
        q.axis_phase_rad[i] = kDegToRad * rng.Uniform(0.0, 360.0);
      }
      if (q.amplitude_m.isZero()) q.amplitude_m = kind.amplitude_m.max;
      break;
    case TrajectoryType::kAsymmetric:
      q.semi_axes_m =
          Eigen::Vector2d(rng.Uniform(kind.semi_axis_u_m), rng.Uniform(kind.semi_axis_v_m));
      q.asymmetry = rng.Uniform(kind.asymmetry);
      q.plane = plane();
      break;
    case TrajectoryType::kLineWave: {
      const double length = rng.Uniform(kind.length_m);
      // A flow relative to the mission (head-on, crossing) or any direction.
      const double heading = kind.heading_deg
                                 ? corridor.heading_rad + kDegToRad * rng.Uniform(*kind.heading_deg)
                                 : rng.Uniform(0.0, kTwoPi);
      const Eigen::Vector3d half =
          0.5 * length * Eigen::Vector3d(std::cos(heading), std::sin(heading), 0);
      q.segment_start_m = q.center_m - half;
      q.segment_end_m = q.center_m + half;
      q.wave_amplitude_m = rng.Uniform(kind.wave_amplitude_m);
      q.wave_cycles = rng.Int(kind.wave_cycles);
      break;
    }
    case TrajectoryType::kVertical:
      q.vertical_amplitude_m = rng.Uniform(kind.vertical_amplitude_m);
      break;
    case TrajectoryType::kStatic:
      break;
  }
  // Velocity is linear in ω: scale it so the peak speed is the drawn one; random direction.
  const double speed = rng.Uniform(kind.speed_mps);
  const double direction = rng.Unit() < 0.5 ? -1.0 : 1.0;
  const double peak = PeakSpeed(Trajectory(q));
  q.angular_speed_radps = direction * speed / peak;
  o.trajectory = Trajectory(q);
  return o;
}

// The leader's copy shifted by `offset` (its shape, motion and phase).
Obstacle Shifted(const Obstacle& leader, const Eigen::Vector3d& offset) {
  Obstacle o = leader;
  TrajectoryParams q = leader.trajectory.params();
  q.center_m += offset;
  q.segment_start_m += offset;
  q.segment_end_m += offset;
  o.trajectory = Trajectory(q);
  return o;
}

// A group of `size` moving obstacles of one kind (size 1: one obstacle), redrawn until the
// leader comes within dynamic_line_distance of the segment and every member keeps the
// endpoint clearance; throws when no attempt passes.
std::vector<Obstacle> DrawGroup(LayoutRng& rng, const LayoutSpec& spec,
                                const TrajectoryKindSpec& kind, const Corridor& corridor, int size,
                                const std::string& source, uint64_t index) {
  const LayoutConstraints& limits = spec.constraints;
  double total_weight = 0.0;
  for (const DynamicShapeSpec& d : spec.dynamic_shapes) total_weight += d.weight;
  std::map<std::string, int> failures;
  std::string detail;
  for (int attempt = 0; attempt < spec.max_attempts; ++attempt) {
    std::vector<Obstacle> group = {DrawMotion(rng, spec, kind, corridor, total_weight)};
    if (spec.dynamic_groups) {
      // The layout's phase (groups share it; the file's episode block draws none).
      const Trajectory& t = group[0].trajectory;
      group[0].trajectory = t.WithPhase(rng.Uniform(0.0, t.period_s()));
    }
    if (size > 1) {
      const double spacing = rng.Uniform(spec.dynamic_groups->spacing_m);
      Eigen::Vector3d v = group[0].trajectory.Velocity(0.0);
      v.z() = 0;
      const Eigen::Vector3d side =
          v.norm() > 1e-9 ? Eigen::Vector3d(-v.y(), v.x(), 0).normalized() : corridor.lateral;
      for (int m = 1; m < size; ++m) {
        const double step = spacing * ((m + 1) / 2) * (m % 2 == 1 ? 1.0 : -1.0);
        group.push_back(Shifted(group[0], step * side));
      }
    }
    const MotionCheck lead =
        CheckMotion(group[0], corridor.a, corridor.b, limits.samples_per_period);
    if (lead.line_distance_m > limits.dynamic_line_distance_m) {
      ++failures["dynamic_line_distance"];
      detail = ToString(kind.type) + " obstacle " + FormatNumber(lead.line_distance_m) +
               " m from the segment at best";
      continue;
    }
    bool clear = true;
    for (size_t i = 0; i < group.size() && clear; ++i) {
      const MotionCheck m =
          i == 0 ? lead : CheckMotion(group[i], corridor.a, corridor.b, limits.samples_per_period);
      clear = std::min(m.start_clearance_m, m.goal_clearance_m) >= limits.endpoint_clearance_m;
    }
    if (!clear) {
      ++failures["endpoint_clearance"];
      detail = ToString(kind.type) + " obstacle" + (size > 1 ? " group" : "") + " within " +
               FormatNumber(limits.endpoint_clearance_m) + " m of the start or goal";
      continue;
    }
    return group;
  }
  FailLayout(source, spec.max_attempts, failures, detail, index);
}

}  // namespace

Corridor::Corridor(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) : a(start), b(goal) {
  Eigen::Vector3d d = b - a;
  d.z() = 0;
  if (d.norm() < 1e-9) d = Eigen::Vector3d::UnitX();
  lateral = Eigen::Vector3d(-d.y(), d.x(), 0).normalized();
  heading_rad = std::atan2(d.y(), d.x());
}

Eigen::Vector3d Corridor::Draw(LayoutRng& rng, const CorridorSpec& spec) const {
  const double s = rng.Uniform(spec.along);
  const double side = rng.Uniform(-spec.half_width_m, spec.half_width_m);
  const double up = rng.Uniform(spec.vertical_m);
  return a + s * (b - a) + side * lateral + up * Eigen::Vector3d::UnitZ();
}

Shape DrawShape(LayoutRng& rng, const ShapeRange& range) {
  Shape shape;
  shape.type = range.shape;
  switch (range.shape) {
    case ShapeType::kSphere:
      shape.radius_m = rng.Uniform(range.radius_m);
      break;
    case ShapeType::kCylinder:
      shape.radius_m = rng.Uniform(range.radius_m);
      shape.height_m = rng.Uniform(range.height_m);
      break;
    case ShapeType::kBox:
      shape.box_size_m = rng.Box(range.box_size_m);
      break;
    case ShapeType::kMesh:  // map files only: a layout never draws one (ShapeTypeNames)
    case ShapeType::kBoxSet:
      break;
  }
  return shape;
}

std::string UniqueName(const std::string& base, std::set<std::string>* names) {
  std::string name = base;
  for (int k = 2; !names->insert(name).second; ++k) name = base + "_" + std::to_string(k);
  return name;
}

std::vector<Obstacle> DrawMovingObstacles(LayoutRng& rng, const LayoutSpec& spec,
                                          const Corridor& corridor, int count,
                                          std::set<std::string>* names, const std::string& source,
                                          uint64_t layout_index) {
  std::vector<Obstacle> out;
  std::vector<int> deck;
  for (int j = 0; j < count;) {
    if (deck.empty()) {
      // A shuffled round of every kind (Fisher-Yates, drawn from the end).
      for (int t = 0; t < static_cast<int>(spec.trajectories.size()); ++t) deck.push_back(t);
      for (int t = static_cast<int>(deck.size()) - 1; t > 0; --t) {
        std::swap(deck[t], deck[rng.Index(static_cast<uint64_t>(t) + 1)]);
      }
    }
    const TrajectoryKindSpec& kind = spec.trajectories[deck.back()];
    deck.pop_back();
    int size = 1;
    if (spec.dynamic_groups && rng.Unit() < spec.dynamic_groups->probability) {
      size = std::min(rng.Int(spec.dynamic_groups->size), count - j);
    }
    for (Obstacle& o : DrawGroup(rng, spec, kind, corridor, size, source, layout_index)) {
      o.name = UniqueName("d" + std::to_string(j++) + "_" + ToString(kind.type), names);
      out.push_back(std::move(o));
    }
  }
  return out;
}

void FailLayout(const std::string& source, int attempts, const std::map<std::string, int>& failures,
                const std::string& detail, uint64_t layout_index) {
  std::string key = "path_check";
  int most = -1;
  for (const auto& [k, n] : failures) {
    if (n > most) most = n, key = k;
  }
  throw ConfigError(source, key == "mission" ? "layout.mission" : "layout.constraints." + key,
                    "not satisfied within " + std::to_string(attempts) + " attempts (layout " +
                        std::to_string(layout_index) + "; last: " + detail +
                        "); widen the ranges or relax the constraint");
}

}  // namespace uavnav::geometry::internal
