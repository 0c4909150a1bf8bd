// Dense, fast traffic in the layout generator (geometry/layout.h: GroupSpec, line_wave
// headings, named trajectory entries): counts per 100 m, peak speeds, crossing and head-on
// flows relative to the mission, groups that move together (same motion and phase, shifted
// sideways), start and goal clear of every obstacle at all times, and the keyed errors.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "layout_checks.h"
#include "test_support.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/episode_sample.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {
namespace {

const LayoutPathCheck& kAccept = test::kAcceptAnyPath;

const char* kTraffic = R"(
name: traffic
bounds: {min: [0, 0, 0], max: [120, 120, 40]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [30, 30, 10]
episode: {random_phase: false}
layout:
  seed: 9
  max_attempts: 500
  area: {size_min: [80, 80, 25], size_max: [120, 120, 40]}
  mission: {distance: [40, 100], altitude: [3, 20], margin: 5}
  corridor: {along: [0.15, 0.85], half_width: 3, vertical: [-1, 1]}
  dynamic:
    per_100m: [20, 40]
    groups: {probability: 0.4, size: [2, 4], spacing: [4, 6]}
    shapes:
      sphere: {radius: [0.8, 1.5]}
    trajectories:
      crossing: {type: line_wave, speed: [1.0, 2.5], length: [14, 30], heading: [70, 110]}
      head_on: {type: line_wave, speed: [1.0, 2.5], length: [14, 30], heading: [-15, 15]}
      circular: {speed: [0.6, 2.5], radius: [2.5, 5.0], planes: [xy, xz]}
  constraints: {cutting_static: 0, dynamic_line_distance: 3, endpoint_clearance: 4,
                safety_distance: 2, uav_radius: 0.3, descent: true, samples_per_period: 400}
)";

std::shared_ptr<const Scenario> Generator(const std::string& text = kTraffic) {
  return std::make_shared<const Scenario>(Scenario::FromYaml(text, "traffic.yaml"));
}

// Peak speed from positions (not the library's velocities), over one period.
double MeasuredPeakSpeed(const Trajectory& t) {
  double best = 0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    const double s = t.period_s() * k / n;
    best = std::max(best, (t.Position(s + 1e-5) - t.Position(s)).norm() / 1e-5);
  }
  return best;
}

// Two obstacles fly one motion (a group) when their offset stays the same over a period.
bool SameMotion(const Obstacle& a, const Obstacle& b) {
  if (a.trajectory.params().type != b.trajectory.params().type) return false;
  const double period = a.trajectory.period_s();
  if (std::abs(period - b.trajectory.period_s()) > 1e-9) return false;
  const Eigen::Vector3d offset = b.trajectory.Position(0) - a.trajectory.Position(0);
  for (int k = 1; k < 50; ++k) {
    const double t = period * k / 50;
    if ((b.trajectory.Position(t) - a.trajectory.Position(t) - offset).norm() > 1e-9) return false;
  }
  return true;
}

TEST_CASE("Traffic: 20-40 moving obstacles per 100 m, up to 2.5 m/s, clear of start and goal",
          "[layout][traffic]") {
  const auto gen = Generator();
  double length_sum = 0, moving = 0, fastest = 0;
  for (uint64_t i = 0; i < 12; ++i) {
    const auto s = SampleLayout(*gen, i, kAccept);
    const double l = (s->goal() - s->start()).norm();
    INFO(s->name() << ", " << l << " m");
    CHECK(s->num_dynamic() >= std::floor(20 * l / 100));
    CHECK(s->num_dynamic() <= std::ceil(40 * l / 100));
    length_sum += l, moving += s->num_dynamic();
    for (const Obstacle& o : s->obstacles()) {
      INFO(o.name);
      const double v = MeasuredPeakSpeed(o.trajectory);
      CHECK(v >= 0.6 - 1e-3);
      CHECK(v <= 2.5 + 1e-3);
      fastest = std::max(fastest, v);
      // Start and goal keep 4 m from the surface at all times (sampled densely).
      const int n = 20000;
      double clearance = INFINITY;
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d c = o.trajectory.Position(o.trajectory.period_s() * k / n);
        clearance =
            std::min({clearance, test::TrueSdf(o, c, s->start()), test::TrueSdf(o, c, s->goal())});
      }
      CHECK(clearance >= 4.0);
    }
  }
  CHECK(100 * moving / length_sum == Approx(30).epsilon(0.15));
  CHECK(fastest > 2.3);  // faster than the UAV's 1.5 m/s
}

TEST_CASE("Traffic: crossing and head-on flows relative to the mission", "[layout][traffic]") {
  const auto gen = Generator();
  int crossing = 0, head_on = 0, other = 0;
  for (uint64_t i = 0; i < 12; ++i) {
    const auto s = SampleLayout(*gen, i, kAccept);
    Eigen::Vector3d mission = s->goal() - s->start();
    mission.z() = 0;
    for (const Obstacle& o : s->obstacles()) {
      if (o.trajectory.params().type != TrajectoryType::kLineWave) continue;
      Eigen::Vector3d d =
          o.trajectory.params().segment_end_m - o.trajectory.params().segment_start_m;
      d.z() = 0;
      // The angle between the flow's line and the mission's, in [0, 90] degrees.
      const double angle =
          std::acos(std::min(1.0, std::abs(d.normalized().dot(mission.normalized())))) * 180 /
          3.141592653589793;
      if (angle >= 70 - 1e-9) {
        ++crossing;
      } else if (angle <= 15 + 1e-9) {
        ++head_on;
      } else {
        ++other;
      }
    }
  }
  CHECK(other == 0);
  CHECK(crossing >= 20);
  CHECK(head_on >= 20);
}

TEST_CASE("Traffic: groups fly one motion with one phase, shifted sideways", "[layout][traffic]") {
  const auto gen = Generator();
  int grouped = 0, total = 0, largest = 1;
  std::vector<double> phases;
  for (uint64_t i = 0; i < 12; ++i) {
    const auto s = SampleLayout(*gen, i, kAccept);
    const int first = s->num_static();
    const std::vector<Obstacle>& o = s->obstacles();
    // Members follow their leader in order: runs of obstacles flying one motion.
    for (int j = first; j < static_cast<int>(o.size());) {
      int end = j + 1;
      while (end < static_cast<int>(o.size()) && SameMotion(o[j], o[end])) ++end;
      const int size = end - j;
      largest = std::max(largest, size);
      total += size;
      phases.push_back(o[j].trajectory.params().phase_s);
      if (size > 1) {
        grouped += size;
        INFO(o[j].name);
        CHECK(size <= 4);
        Eigen::Vector3d v = o[j].trajectory.Velocity(0);
        v.z() = 0;
        for (int m = j + 1; m < end; ++m) {
          const Eigen::Vector3d offset = o[m].trajectory.Position(0) - o[j].trajectory.Position(0);
          CHECK(offset.z() == Approx(0).margin(1e-9));
          CHECK(std::abs(offset.dot(v.normalized())) < 1e-9);  // sideways to the motion
          // Alternately to either side at 1, 1, 2, ... spacings of 4-6 m.
          const double steps = (m - j + 1) / 2;
          CHECK(offset.norm() >= 4 * steps - 1e-9);
          CHECK(offset.norm() <= 6 * steps + 1e-9);
          CHECK(o[m].trajectory.params().phase_s == o[j].trajectory.params().phase_s);
          CHECK(o[m].shape.radius_m == o[j].shape.radius_m);
        }
      }
      j = end;
    }
  }
  CHECK(largest == 4);
  // 40 % of the draws lead a group of 2-4 (mean 3): about two thirds of the obstacles fly in one.
  CHECK(grouped > total / 2);
  CHECK(grouped < total * 9 / 10);
  // The layout draws the phases (not all zero), and an episode flies them as drawn.
  int nonzero = 0;
  for (double p : phases) nonzero += p > 0;
  CHECK(nonzero > static_cast<int>(phases.size()) * 9 / 10);
  const auto layout = SampleLayout(*gen, 3, kAccept);
  const EpisodeSample e = SampleEpisodeOn(layout, 3, 3);
  for (int j = 0; j < layout->num_dynamic(); ++j) {
    CHECK(e.phase_s[j] ==
          layout->obstacles()[layout->dynamic_index(j)].trajectory.params().phase_s);
  }
}

TEST_CASE("Every bad traffic key is a keyed error", "[layout][traffic][errors]") {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"probability: 0.4", "probability: 1.5",
       "traffic.yaml: layout.dynamic.groups.probability: must be in [0, 1], got 1.5"},
      {"size: [2, 4]", "size: [1, 4]",
       "traffic.yaml: layout.dynamic.groups.size: must be >= 2, got 1"},
      {"spacing: [4, 6]}", "spacing: [0, 6]}",
       "traffic.yaml: layout.dynamic.groups.spacing: must be > 0, got 0"},
      {"spacing: [4, 6]}", "spacing: [4, 6], formation: line}",
       "traffic.yaml: layout.dynamic.groups.formation: unknown key (allowed: probability, size, "
       "spacing)"},
      {"episode: {random_phase: false}", "episode: {random_phase: true}",
       "traffic.yaml: episode.random_phase: must be false with layout.dynamic.groups (a group's "
       "members share the phase the layout draws), got true"},
      {"crossing: {type: line_wave,", "crossing: {type: zigzag,",
       "traffic.yaml: layout.dynamic.trajectories.crossing.type: unknown trajectory type "
       "'zigzag' for a moving obstacle (expected circular, helix, lissajous, asymmetric, "
       "line_wave, vertical)"},
      {"heading: [70, 110]", "heading: [110, 70]",
       "traffic.yaml: layout.dynamic.trajectories.crossing.heading: empty range: min > max, got "
       "[110, 70]"},
      {"planes: [xy, xz]}", "planes: [xy, xz], heading: 10}",
       "traffic.yaml: layout.dynamic.trajectories.circular.heading: unknown key (allowed: "
       "planes, radius, speed, type)"},
  };
  for (const Case& c : cases) {
    INFO(c.to);
    CHECK_THROWS_WITH(Scenario::FromYaml(test::Edit(kTraffic, c.from, c.to), "traffic.yaml"),
                      c.message);
  }
}

}  // namespace
}  // namespace uavnav::geometry
