// The layout generator: SampleLayout draws (scenario, layout index) into a fixed scenario.
#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "layout_constraints.h"
#include "layout_map_draw.h"
#include "layout_moving.h"
#include "layout_rng.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/layout_map.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using core::FormatNumber;
using core::kDegToRad;
using internal::CheckStatic;
using internal::Corridor;
using internal::DrawShape;
using internal::LayoutRng;
using internal::UniqueName;

constexpr double kTwoPi = 6.283185307179586476925;

// A count from a density per 100 m over length_m, rounded stochastically (unbiased).
int DensityCount(LayoutRng& rng, const Range& per_100m, double length_m) {
  return rng.RoundStochastically(rng.Uniform(per_100m) * length_m / 100.0);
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
    std::set<std::string> file_names;
    for (const Obstacle& o : gen.obstacles_) file_names.insert(o.name);
    // A whole-area map: the same area and obstacles for every mission of the map.
    std::optional<internal::DrawnMap> map;
    if (spec.map) {
      map = internal::DrawMap(spec, gen.bounds_min_, gen.bounds_max_, MapIndex(spec, index),
                              &file_names);
    }

    for (int attempt = 0; attempt < spec.max_attempts; ++attempt) {
      Scenario s = gen;
      s.layout_.reset();
      s.name_ = gen.name_ + "[" + std::to_string(index) + "]";
      if (map) {
        s.bounds_max_ = map->bounds_max;
      } else if (spec.area) {
        s.bounds_max_ = s.bounds_min_ + rng.Box(spec.area->size_m);
      }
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
      std::set<std::string> names = file_names;

      // Static obstacles: the file's, the map's, then the generated ones.
      std::vector<Obstacle> statics(gen.obstacles_.begin(),
                                    gen.obstacles_.begin() + gen.num_static_);
      if (map) statics.insert(statics.end(), map->obstacles.begin(), map->obstacles.end());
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
      for (Obstacle& o :
           internal::DrawMovingObstacles(rng, spec, corridor, count, &names, gen.source_, index)) {
        s.obstacles_.push_back(std::move(o));
      }
      return std::make_shared<const Scenario>(std::move(s));
    }
    internal::FailLayout(gen.source_, spec.max_attempts, failures, detail, index);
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
