// Per-episode difficulty measures (episode_difficulty.h states what each one is).
#include "uavnav/geometry/episode_difficulty.h"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scene_summary.h"

namespace uavnav::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kGolden = 0.6180339887498949;

// Signed distance from the segment's point at fraction s to a static obstacle's surface:
// convex in s (the signed distance to a convex set is a convex function).
struct AlongSegment {
  const Obstacle& obstacle;
  Eigen::Vector3d center, a, b;

  double operator()(double s) const {
    return SignedDistanceToShape(obstacle, center, a + s * (b - a), nullptr);
  }
};

// The minimiser of a convex function on [0, 1] by golden-section search (to ~1e-12).
double Minimize(const AlongSegment& f) {
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 64; ++it) {
    if (f1 < f2) {
      hi = x2, x2 = x1, f2 = f1;
      x1 = hi - kGolden * (hi - lo), f1 = f(x1);
    } else {
      lo = x1, x1 = x2, f1 = f2;
      x2 = lo + kGolden * (hi - lo), f2 = f(x2);
    }
  }
  // The ends can be the minimum too (the search only closes in on them).
  double best = 0.5 * (lo + hi);
  for (double end : {0.0, 1.0}) {
    if (f(end) < f(best)) best = end;
  }
  return best;
}

// The point between `inside` (f < level) and `outside` (f >= level) where f crosses level.
double Crossing(const AlongSegment& f, double inside, double outside, double level) {
  for (int it = 0; it < 60; ++it) {
    const double mid = 0.5 * (inside + outside);
    (f(mid) < level ? inside : outside) = mid;
  }
  return 0.5 * (inside + outside);
}

// Smallest signed distance from the segment to a static obstacle's surface, metres.
double StaticSegmentDistance(const Obstacle& o, const Eigen::Vector3d& a,
                             const Eigen::Vector3d& b) {
  const AlongSegment f{o, o.trajectory.Position(0.0), a, b};
  return f(Minimize(f));
}

}  // namespace

void DifficultySettings::Validate() const {
  const auto fail = [](const char* key, const std::string& what) {
    throw ConfigError("difficulty", key, what);
  };
  if (!(uav_radius_m > 0) || !std::isfinite(uav_radius_m))
    fail("uav_radius_m", "must be > 0, got " + core::FormatNumber(uav_radius_m));
  if (!(uav_speed_limit_mps > 0) || !std::isfinite(uav_speed_limit_mps))
    fail("uav_speed_limit_mps", "must be > 0, got " + core::FormatNumber(uav_speed_limit_mps));
  if (!(near_line_m >= 0) || !std::isfinite(near_line_m))
    fail("near_line_m", "must be >= 0, got " + core::FormatNumber(near_line_m));
  if (samples_per_period < 16)
    fail("samples_per_period", "must be >= 16, got " + std::to_string(samples_per_period));
}

double ReferenceOverStraight(double reference_length_m, double straight_line_m) {
  return reference_length_m > 0 && straight_line_m > 0 ? reference_length_m / straight_line_m
                                                       : kNaN;
}

double BlockedFraction(const std::vector<Obstacle>& obstacles, const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b, double inflation_m) {
  const double length = (b - a).norm();
  if (!(length > 0)) return 0.0;
  std::vector<std::pair<double, double>> blocked;  // intervals of the fraction s
  for (const Obstacle& o : obstacles) {
    if (o.dynamic || o.trajectory.is_dynamic()) continue;
    const Eigen::Vector3d center = o.trajectory.Position(0.0);
    // Far from the segment: skip without a search.
    if (DistanceToSegment(center, a, b) - o.shape.BoundingRadius() >= inflation_m) continue;
    const AlongSegment f{o, center, a, b};
    const double closest = Minimize(f);
    if (!(f(closest) < inflation_m)) continue;
    const double from = f(0.0) < inflation_m ? 0.0 : Crossing(f, closest, 0.0, inflation_m);
    const double to = f(1.0) < inflation_m ? 1.0 : Crossing(f, closest, 1.0, inflation_m);
    blocked.emplace_back(from, to);
  }
  std::sort(blocked.begin(), blocked.end());
  double covered = 0.0, end = 0.0;
  for (const auto& [from, to] : blocked) {
    const double begin = std::max(from, end);
    if (to > begin) covered += to - begin;
    end = std::max(end, to);
  }
  return std::clamp(covered, 0.0, 1.0);
}

EpisodeDifficulty MeasureDifficulty(const World& world, const DifficultySettings& settings,
                                    double reference_length_m) {
  settings.Validate();
  const Scenario& scenario = world.scenario();
  const Eigen::Vector3d a = scenario.start(), b = scenario.goal();
  EpisodeDifficulty d;
  d.straight_line_m = (b - a).norm();
  d.reference_over_straight = ReferenceOverStraight(reference_length_m, d.straight_line_m);
  d.blocked_fraction = BlockedFraction(scenario.obstacles(), a, b, settings.uav_radius_m);
  int near = 0;
  double fastest = 0.0;
  for (int i : world.active()) {
    const Obstacle& o = scenario.obstacles()[i];
    const Trajectory& motion = world.trajectory(i);
    if (!motion.is_dynamic()) {
      // Far from the segment (a map's many pieces): the count is the same without a search.
      const Eigen::Vector3d center = o.trajectory.Position(0.0);
      if (DistanceToSegment(center, a, b) - o.shape.BoundingRadius() > settings.near_line_m) {
        continue;
      }
      near += StaticSegmentDistance(o, a, b) <= settings.near_line_m;
      continue;
    }
    fastest = std::max(fastest, PeakSpeed(motion));
    const double period = motion.period_s();
    double closest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < settings.samples_per_period; ++k) {
      const double t = period * k / settings.samples_per_period;
      closest = std::min(closest, DistanceToSegment(motion.Position(t), a, b));
    }
    near += closest - o.shape.BoundingRadius() <= settings.near_line_m;
  }
  d.obstacles_per_100m = d.straight_line_m > 0 ? 100.0 * near / d.straight_line_m : kNaN;
  d.speed_over_uav = fastest / settings.uav_speed_limit_mps;
  return d;
}

}  // namespace uavnav::geometry
