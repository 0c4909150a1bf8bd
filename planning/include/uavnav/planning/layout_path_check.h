#pragma once
/**
 * @file
 * The path check of procedural layouts (geometry::LayoutPathCheck) with OMPL RRT*.
 */

#include <cstdint>

#include "uavnav/geometry/layout.h"
#include "uavnav/planning/planner_config.h"

namespace uavnav::planning {

/**
 * The planner settings of the layout path check: RRT*, climbing only (the UAV cannot descend,
 * DESIGN §3), no simplification, stop at the first solution or after 20 000 iterations. An
 * iteration budget and fixed seeds make the answer the same on every run and thread; the clock
 * limit (30 s) only guards against a pathological scene.
 */
PlannerConfig LayoutPathCheckPlanner();

/**
 * geometry::LayoutPathCheck backed by ReferencePlanner: true when RRT* with `config` (its
 * safety_distance_m and uav_radius_m replaced by the layout's constraints) solves the
 * candidate's start → goal query around its static obstacles. Deterministic and thread-safe.
 * geometry::SampleEpisode / SampleLayout take it; everything that flies generated layouts (the
 * env, `uavnav scene`) passes this one, so a layout seed means the same layout everywhere.
 */
geometry::LayoutPathCheck MakeLayoutPathCheck(PlannerConfig config = LayoutPathCheckPlanner());

}  // namespace uavnav::planning
