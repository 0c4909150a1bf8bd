// Scenario::WithMission: a scenario flying a mission given on the command line or from Python.
#include <algorithm>
#include <string>

#include "layout_constraints.h"
#include "uavnav/core/yaml_reader.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

std::string PointText(const Eigen::Vector3d& p) {
  return "[" + core::FormatNumber(p.x()) + ", " + core::FormatNumber(p.y()) + ", " +
         core::FormatNumber(p.z()) + "]";
}

}  // namespace

Scenario Scenario::WithMission(const std::optional<Eigen::Vector3d>& start,
                               const std::optional<Eigen::Vector3d>& goal,
                               const std::string& source, const std::string& start_key,
                               const std::string& goal_key) const {
  Scenario s = *this;
  if (start) s.start_ = *start;
  if (goal) s.goal_ = *goal;
  // The highest corner every layout's area holds (the bounds without an area key).
  Eigen::Vector3d top = bounds_max_;
  double clearance = kMissionEndpointClearanceM;
  if (layout_) {
    auto spec = std::make_shared<LayoutSpec>(*layout_);
    if (start) spec->start.reset();
    if (goal) spec->goal.reset();
    // A mission given in full replaces the generator's; half a mission keeps the other end's
    // draw only where the generator has a box for it.
    if (start || goal) spec->mission.reset();
    if (spec->area) top = bounds_min_ + spec->area->size_m.min;
    clearance = spec->constraints.endpoint_clearance_m;
    s.layout_ = spec;
  }
  const auto check = [&](const std::optional<Eigen::Vector3d>& p, const std::string& key) {
    if (!p) return;
    const std::string got = ", got " + PointText(*p);
    if (!p->allFinite()) throw ConfigError(source, key, "must be finite" + got);
    if ((p->array() < bounds_min_.array()).any() || (p->array() > top.array()).any()) {
      throw ConfigError(source, key,
                        "outside the " +
                            std::string(top == bounds_max_ ? "bounds" : "smallest area") + " [" +
                            PointText(bounds_min_) + ", " + PointText(top) + "]" + got);
    }
    if (p->z() < min_altitude_) {
      throw ConfigError(source, key,
                        "below min_altitude (" + core::FormatNumber(min_altitude_) + " m)" + got);
    }
    // Every obstacle of the file, at all times: a static one at its place, a moving one over
    // its period (the generator's constraint for the obstacles it draws).
    for (const Obstacle& o : obstacles_) {
      const double c = o.dynamic
                           ? internal::CheckMotion(o, *p, *p, 2000).start_clearance_m
                           : SignedDistanceToShape(o, o.trajectory.Position(0.0), *p, nullptr);
      if (c < clearance) {
        throw ConfigError(source, key,
                          "within " + core::FormatNumber(clearance) + " m of obstacle '" + o.name +
                              "' (" + core::FormatNumber(std::max(c, 0.0)) + " m)" + got);
      }
    }
  };
  check(start, start_key);
  check(goal, goal_key);
  // Half a mission on a generator that drew both ends: the other end is the file's point now.
  if (layout_ && layout_->mission && !start != !goal) {
    if (!start) check(s.start_, start_key);
    if (!goal) check(s.goal_, goal_key);
  }
  return s;
}

}  // namespace uavnav::geometry
