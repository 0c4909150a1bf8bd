// The layout generator: SampleLayout draws (scenario, layout index) into a fixed scenario.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

#include "layout_constraints.h"
#include "layout_rng.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using core::FormatNumber;
using core::kDegToRad;
using internal::CheckMotion;
using internal::CheckStatic;
using internal::LayoutRng;
using internal::MotionCheck;

constexpr double kTwoPi = 6.283185307179586476925;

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
  }
  return shape;
}

// The start→goal segment and its horizontal normal (for corridor offsets).
struct Corridor {
  Eigen::Vector3d a, b, lateral;

  Corridor(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) : a(start), b(goal) {
    Eigen::Vector3d d = b - a;
    d.z() = 0;
    if (d.norm() < 1e-9) d = Eigen::Vector3d::UnitX();
    lateral = Eigen::Vector3d(-d.y(), d.x(), 0).normalized();
  }

  // A point on the segment at fraction U(along), moved sideways and up by the corridor's ranges.
  Eigen::Vector3d Draw(LayoutRng& rng, const CorridorSpec& spec) const {
    const double s = rng.Uniform(spec.along);
    const double side = rng.Uniform(-spec.half_width_m, spec.half_width_m);
    const double up = rng.Uniform(spec.vertical_m);
    return a + s * (b - a) + side * lateral + up * Eigen::Vector3d::UnitZ();
  }
};

// A count from a density per 100 m over length_m, rounded stochastically (unbiased).
int DensityCount(LayoutRng& rng, const Range& per_100m, double length_m) {
  const double x = rng.Uniform(per_100m) * length_m / 100.0;
  const double whole = std::floor(x);
  return static_cast<int>(whole) + (rng.Unit() < x - whole ? 1 : 0);
}

// Start and goal of a MissionSpec in the bounds [lo_bounds, hi_bounds]; false when no draw of
// the attempt budget fits (the caller counts it as a failed attempt).
bool DrawMission(LayoutRng& rng, const MissionSpec& m, const Eigen::Vector3d& bounds_min,
                 const Eigen::Vector3d& bounds_max, Eigen::Vector3d* start, Eigen::Vector3d* goal) {
  Eigen::Vector3d lo = bounds_min, hi = bounds_max;
  lo.x() += m.margin_m;
  lo.y() += m.margin_m;
  hi.x() -= m.margin_m;
  hi.y() -= m.margin_m;
  lo.z() = std::max(bounds_min.z(), m.altitude_m.min);
  hi.z() = std::min(bounds_max.z() - m.margin_m, m.altitude_m.max);
  if ((hi.array() < lo.array()).any()) return false;
  const double reach = (hi - lo).norm();
  if (m.distance_m.min > reach) return false;
  constexpr int kDraws = 1000;
  for (int k = 0; k < kDraws; ++k) {
    const double d = rng.Uniform(m.distance_m.min, std::min(m.distance_m.max, reach));
    const double dz_most = std::min(d, hi.z() - lo.z());
    const double dz = rng.Uniform(-dz_most, dz_most);
    const double h = std::sqrt(std::max(0.0, d * d - dz * dz));
    const double heading = rng.Uniform(0.0, kTwoPi);
    const Eigen::Vector3d delta(h * std::cos(heading), h * std::sin(heading), dz);
    Eigen::Vector3d from, to;
    bool fits = true;
    for (int i = 0; i < 3; ++i) {
      from[i] = lo[i] - std::min(0.0, delta[i]);
      to[i] = hi[i] - std::max(0.0, delta[i]);
      fits = fits && from[i] <= to[i];
    }
    if (!fits) continue;
    for (int i = 0; i < 3; ++i) (*start)[i] = rng.Uniform(from[i], to[i]);
    *goal = *start + delta;
    return true;
  }
  return false;
}

std::string UniqueName(const std::string& base, std::set<std::string>* names) {
  std::string name = base;
  for (int k = 2; !names->insert(name).second; ++k) name = base + "_" + std::to_string(k);
  return name;
}

}  // namespace

double PeakSpeed(const Trajectory& trajectory, int samples) {
  const double period = trajectory.period_s();
  if (period <= 0) return 0.0;
  double best = 0.0, best_t = 0.0;
  for (int k = 0; k < samples; ++k) {
    const double t = period * k / samples;
    const double v = trajectory.Velocity(t).norm();
    if (v > best) best = v, best_t = t;
  }
  // Refine around the best sample by golden-section search (the speed is smooth).
  const double h = period / samples;
  double lo = best_t - h, hi = best_t + h;
  const double g = 0.6180339887498949;
  for (int it = 0; it < 60; ++it) {
    const double x1 = hi - g * (hi - lo), x2 = lo + g * (hi - lo);
    if (trajectory.Velocity(x1).norm() < trajectory.Velocity(x2).norm()) {
      lo = x1;
    } else {
      hi = x2;
    }
  }
  return std::max(best, trajectory.Velocity(0.5 * (lo + hi)).norm());
}

/** Builds layouts (friend of Scenario). */
class LayoutBuilder {
 public:
  static std::shared_ptr<const Scenario> Build(const Scenario& gen, uint64_t index,
                                               const LayoutPathCheck& path_check) {
    if (!gen.layout_) return std::make_shared<const Scenario>(gen);
    const LayoutSpec& spec = *gen.layout_;
    const LayoutConstraints& limits = spec.constraints;
    if (limits.path_check && !path_check) {
      throw std::invalid_argument(
          gen.source_ +
          ": layout.constraints.path_check is on but no path check was given "
          "(pass planning::MakeLayoutPathCheck(), or set path_check: false)");
    }
    LayoutRng rng(spec.seed, index);
    std::map<std::string, int> failures;  // constraint key -> failed attempts
    std::string detail;                   // the last failure, for the message

    for (int attempt = 0; attempt < spec.max_attempts; ++attempt) {
      Scenario s = gen;
      s.layout_.reset();
      s.name_ = gen.name_ + "[" + std::to_string(index) + "]";
      if (spec.area) s.bounds_max_ = s.bounds_min_ + rng.Box(spec.area->size_m);
      if (spec.start) s.start_ = rng.Box(*spec.start);
      if (spec.goal) s.goal_ = rng.Box(*spec.goal);
      if (spec.mission &&
          !DrawMission(rng, *spec.mission, s.bounds_min_, s.bounds_max_, &s.start_, &s.goal_)) {
        ++failures["mission"];
        detail = "no start and goal at the drawn distance fit in the drawn area";
        continue;
      }
      const double length_m = (s.goal_ - s.start_).norm();
      const Corridor corridor(s.start_, s.goal_);
      std::set<std::string> names;
      for (const Obstacle& o : gen.obstacles_) names.insert(o.name);

      // Static obstacles: the file's, then the generated ones.
      std::vector<Obstacle> statics(gen.obstacles_.begin(),
                                    gen.obstacles_.begin() + gen.num_static_);
      int k = 0;
      for (const StaticKindSpec& kind : spec.static_kinds) {
        const int count =
            kind.per_100m ? DensityCount(rng, *kind.per_100m, length_m) : rng.Int(kind.count);
        for (int j = 0; j < count; ++j, ++k) {
          Obstacle o;
          o.shape = DrawShape(rng, kind.size);
          o.rpy_deg = rng.Box(kind.rpy_deg);
          const Eigen::Vector3d rpy = kDegToRad * o.rpy_deg;
          o.rotation = RotationFromRpy(rpy[0], rpy[1], rpy[2]);
          TrajectoryParams q;
          q.center_m = corridor.Draw(rng, spec.corridor);
          if (kind.z_m) q.center_m.z() = rng.Uniform(*kind.z_m);
          o.trajectory = Trajectory(q);
          o.name = UniqueName("s" + std::to_string(k) + "_" + ToString(o.shape.type), &names);
          statics.push_back(o);
        }
      }
      const std::vector<Obstacle> fixed_dynamic(gen.obstacles_.begin() + gen.num_static_,
                                                gen.obstacles_.end());
      const std::string failed =
          CheckStatic(s.start_, s.goal_, limits, statics, fixed_dynamic, &detail);
      if (!failed.empty()) {
        ++failures[failed];
        continue;
      }
      s.obstacles_ = statics;
      s.num_static_ = static_cast<int>(statics.size());
      if (limits.path_check) {
        const auto candidate = std::make_shared<const Scenario>(s);
        if (!path_check(candidate, limits)) {
          ++failures["path_check"];
          detail = "no path for the UAV sphere at the safety distance past the static obstacles";
          continue;
        }
      }

      // Moving obstacles: the file's, then the generated ones, each redrawn until it fits.
      s.obstacles_.insert(s.obstacles_.end(), fixed_dynamic.begin(), fixed_dynamic.end());
      const int count = spec.dynamic_per_100m ? DensityCount(rng, *spec.dynamic_per_100m, length_m)
                                              : rng.Int(spec.dynamic_count);
      std::vector<int> deck;
      for (int j = 0; j < count; ++j) {
        if (deck.empty()) {
          // A shuffled round of every kind (Fisher-Yates, drawn from the end).
          for (int t = 0; t < static_cast<int>(spec.trajectories.size()); ++t) deck.push_back(t);
          for (int t = static_cast<int>(deck.size()) - 1; t > 0; --t) {
            std::swap(deck[t], deck[rng.Index(static_cast<uint64_t>(t) + 1)]);
          }
        }
        const TrajectoryKindSpec& kind = spec.trajectories[deck.back()];
        deck.pop_back();
        Obstacle o = DrawMoving(rng, spec, kind, corridor, s, index);
        o.name = UniqueName("d" + std::to_string(j) + "_" + ToString(kind.type), &names);
        s.obstacles_.push_back(std::move(o));
      }
      return std::make_shared<const Scenario>(std::move(s));
    }
    Fail(gen.source_, spec.max_attempts, failures, detail, index);
  }

 private:
  // One generated moving obstacle, redrawn until it passes; throws when none does.
  static Obstacle DrawMoving(LayoutRng& rng, const LayoutSpec& spec, const TrajectoryKindSpec& kind,
                             const Corridor& corridor, const Scenario& s, uint64_t index) {
    const LayoutConstraints& limits = spec.constraints;
    double total_weight = 0.0;
    for (const DynamicShapeSpec& d : spec.dynamic_shapes) total_weight += d.weight;
    std::map<std::string, int> failures;
    std::string detail;
    for (int attempt = 0; attempt < spec.max_attempts; ++attempt) {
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
          const double heading = rng.Uniform(0.0, kTwoPi);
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

      const MotionCheck m = CheckMotion(o, s.start_, s.goal_, limits.samples_per_period);
      if (m.line_distance_m > limits.dynamic_line_distance_m) {
        ++failures["dynamic_line_distance"];
        detail = ToString(kind.type) + " obstacle " + FormatNumber(m.line_distance_m) +
                 " m from the segment at best";
        continue;
      }
      if (std::min(m.start_clearance_m, m.goal_clearance_m) < limits.endpoint_clearance_m) {
        ++failures["endpoint_clearance"];
        detail = ToString(kind.type) + " obstacle within " +
                 FormatNumber(limits.endpoint_clearance_m) + " m of the start or goal";
        continue;
      }
      return o;
    }
    Fail(s.source_, spec.max_attempts, failures, detail, index);
  }

  [[noreturn]] static void Fail(const std::string& source, int attempts,
                                const std::map<std::string, int>& failures,
                                const std::string& detail, uint64_t index) {
    std::string key = "path_check";
    int most = -1;
    for (const auto& [k, n] : failures) {
      if (n > most) most = n, key = k;
    }
    throw ConfigError(source, key == "mission" ? "layout.mission" : "layout.constraints." + key,
                      "not satisfied within " + std::to_string(attempts) + " attempts (layout " +
                          std::to_string(index) + "; last: " + detail +
                          "); widen the ranges or relax the constraint");
  }
};

uint64_t LayoutIndex(const Scenario& scenario, uint64_t episode_seed) {
  return scenario.layout() ? episode_seed / scenario.layout()->episodes_per_layout : 0;
}

std::shared_ptr<const Scenario> SampleLayout(const Scenario& scenario, uint64_t layout_index,
                                             const LayoutPathCheck& path_check) {
  return LayoutBuilder::Build(scenario, layout_index, path_check);
}

}  // namespace uavnav::geometry
