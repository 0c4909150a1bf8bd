#pragma once
/** @file OMPL set-up shared by ReferencePlanner and the benchmark runner (not installed). */

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>
#include <cstdint>

#include "planning_internal.h"
#include "uavnav/planning/planner_config.h"

namespace uavnav::planning::internal {

/** The 3 coordinates of an R³ state. */
Eigen::Vector3d ToVector(const ompl::base::State* state);

/**
 * A non-zero 32-bit seed for OMPL from a seed and a stream number: the low 32 bits of
 * core::MixSeed(seed << 32 | stream, 0) (zero maps to 1, which OMPL refuses).
 */
uint32_t OmplSeed(uint32_t seed, uint32_t stream);

/** Space information and problem definition of one query. */
struct OmplProblem {
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
};

/**
 * R³ within [low, high] with samplers seeded from `seed` (one stream per allocation, in order),
 * validity = field clearance >= required_m (reported by clearance()), motion checks every
 * config.validity_resolution_m, climbing-only motions if config.monotone_altitude, and a
 * path-length objective. `field` must outlive the returned objects.
 */
OmplProblem MakeOmplProblem(const PlannerConfig& config, const Eigen::Vector3d& low,
                            const Eigen::Vector3d& high, const ClearanceField* field,
                            double required_m, const Eigen::Vector3d& start,
                            const Eigen::Vector3d& goal, uint32_t seed);

/** The configured planner, its own generator seeded where OMPL lets us (RRT*, PRM*). */
ompl::base::PlannerPtr MakePlanner(const PlannerConfig& config,
                                   const ompl::base::SpaceInformationPtr& si, uint32_t seed);

/** Bounded vertex reduction and shortcutting with a seeded PathSimplifier. */
void SimplifyPath(const ompl::base::SpaceInformationPtr& si, uint32_t seed,
                  ompl::geometric::PathGeometric* path);

}  // namespace uavnav::planning::internal
