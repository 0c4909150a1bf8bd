#pragma once
// The layout constraints of DESIGN §2/§9 checked on one generated layout with the test's own
// closed-form distances and dense sampling (20 000 points), independent of the generator's
// checks. Used by the geometry and planning layout tests.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "geometry/test_support.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::test {

/** A path check that accepts every layout (the geometry tests do not link planning). */
inline const geometry::LayoutPathCheck kAcceptAnyPath =
    [](const std::shared_ptr<const geometry::Scenario>&, const geometry::LayoutConstraints&) {
      return true;
    };

/** `text` with its first `from` replaced by `to` (which must be there). */
inline std::string Edit(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  REQUIRE(at != std::string::npos);
  return text.replace(at, from.size(), to);
}

/** The static obstacles of a layout alone, as a scenario (through its exported YAML). */
inline std::shared_ptr<const geometry::Scenario> StaticOnly(const geometry::Scenario& layout) {
  std::string yaml = geometry::ScenarioToYaml(layout);
  yaml = yaml.substr(0, yaml.find("dynamic_obstacles:")) + "dynamic_obstacles: []\n";
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(yaml, "static"));
}

/** A file of the source tree, e.g. "configs/scenarios/generated_test.yaml". */
inline std::string ReadSourceFile(const std::string& relative) {
  std::ifstream in(SourceDir() + "/" + relative);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline double SegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                              const Eigen::Vector3d& b) {
  const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + s * (b - a))).norm();
}

/** What a layout must keep (the constraints section of the generator file). */
struct LayoutLimits {
  int cutting_static = 3;
  double cut_distance_m = 2.3;       ///< uav_radius + safety_distance
  double line_distance_m = 3.0;      ///< every moving centre comes this close to the segment
  double endpoint_clearance_m = 4.0;
  double min_speed_mps = 0.4, max_speed_mps = 1.5;  ///< peak speed range of moving obstacles
  double min_bounding_m = 1.0, max_bounding_m = 2.0;
};

/** CHECKs every constraint on `layout`; returns the set of trajectory kinds it holds. */
inline std::set<geometry::TrajectoryType> CheckLayoutConstraints(const geometry::Scenario& layout,
                                                                 const LayoutLimits& limits) {
  std::set<geometry::TrajectoryType> kinds;
  const Eigen::Vector3d a = layout.start(), b = layout.goal();
  int cutting = 0;
  for (const geometry::Obstacle& o : layout.obstacles()) {
    INFO(layout.name() << " " << o.name);
    if (!o.dynamic) {
      const Eigen::Vector3d c = o.trajectory.Position(0);
      double best = INFINITY;
      for (int k = 0; k <= 20000; ++k) best = std::min(best, TrueSdf(o, c, a + (b - a) * (k / 20000.0)));
      cutting += best < limits.cut_distance_m;
      CHECK(TrueSdf(o, c, a) >= limits.endpoint_clearance_m);
      CHECK(TrueSdf(o, c, b) >= limits.endpoint_clearance_m);
      continue;
    }
    kinds.insert(o.trajectory.params().type);
    const double period = o.trajectory.period_s();
    REQUIRE(period > 0);
    double line = INFINITY, start = INFINITY, goal = INFINITY, v_max = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      const double t = period * k / n;
      const Eigen::Vector3d c = o.trajectory.Position(t);
      // Speed from positions (not the library's velocity) over 0.1 ms.
      v_max = std::max(v_max, (o.trajectory.Position(t + 1e-4) - c).norm() / 1e-4);
      line = std::min(line, SegmentDistance(c, a, b));
      start = std::min(start, TrueSdf(o, c, a));
      goal = std::min(goal, TrueSdf(o, c, b));
    }
    CHECK(line <= limits.line_distance_m);
    CHECK(start >= limits.endpoint_clearance_m);
    CHECK(goal >= limits.endpoint_clearance_m);
    CHECK(v_max >= limits.min_speed_mps - 1e-3);
    CHECK(v_max <= limits.max_speed_mps + 1e-3);
    CHECK(o.shape.BoundingRadius() >= limits.min_bounding_m);
    CHECK(o.shape.BoundingRadius() <= limits.max_bounding_m);
  }
  CHECK(cutting >= limits.cutting_static);
  return kinds;
}

}  // namespace uavnav::test
