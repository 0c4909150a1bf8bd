#pragma once
/**
 * @file Internal: the layout generator's draws around the start→goal segment (the corridor),
 * its moving obstacles (alone or in groups), and the error a layout that cannot be drawn
 * throws.
 */

#include <Eigen/Core>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "layout_rng.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry::internal {

/** The start→goal segment and its horizontal normal (for corridor offsets). */
struct Corridor {
  /** The segment's ends and its horizontal unit normal. */
  Eigen::Vector3d a, b, lateral;
  /** Heading of the segment in the horizontal plane, radians (atan2 of its direction). */
  double heading_rad = 0.0;

  Corridor(const Eigen::Vector3d& start, const Eigen::Vector3d& goal);

  /** A point on the segment at fraction U(along), moved sideways and up by the corridor's ranges.
   */
  Eigen::Vector3d Draw(LayoutRng& rng, const CorridorSpec& spec) const;
};

/** A shape with its sizes uniform in `range`. */
Shape DrawShape(LayoutRng& rng, const ShapeRange& range);

/** A name from `base` not yet in `names` (base, base_2, base_3, ...), added to them. */
std::string UniqueName(const std::string& base, std::set<std::string>* names);

/**
 * The generated moving obstacles of a layout whose mission is the corridor's segment: `count`
 * of them, kinds dealt from shuffled rounds, each (or each group, with spec.dynamic_groups)
 * redrawn until it passes the constraints (layout.h, step 4); named d<j>_<type> (a group's
 * members d<j>_<type>, d<j+1>_<type>, ... in order).
 * @throws ConfigError naming the constraint that failed most when one cannot be drawn.
 */
std::vector<Obstacle> DrawMovingObstacles(LayoutRng& rng, const LayoutSpec& spec,
                                          const Corridor& corridor, int count,
                                          std::set<std::string>* names, const std::string& source,
                                          uint64_t layout_index);

/**
 * Throws the ConfigError of a layout that could not be drawn: the constraint key that failed
 * most often (`failures`: key → failed attempts; "mission" names layout.mission, any other
 * key layout.constraints.<key>), with the last failure's `detail`.
 */
[[noreturn]] void FailLayout(const std::string& source, int attempts,
                             const std::map<std::string, int>& failures, const std::string& detail,
                             uint64_t layout_index);

}  // namespace uavnav::geometry::internal
