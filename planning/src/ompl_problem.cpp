#include "ompl_problem.h"

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <memory>
#include <utility>

#include "uavnav/core/random.h"

namespace uavnav::planning::internal {

namespace ob = ompl::base;
namespace og = ompl::geometric;

Eigen::Vector3d ToVector(const ob::State* state) {
  const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
  return {s->values[0], s->values[1], s->values[2]};
}

namespace {

/** A uniform sampler whose generator is seeded locally (not from OMPL's global sequence). */
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/** Any planner whose own `rng_` member (RRT*'s goal bias, PRM*'s roadmap) we reseed. */
template <class Base>
class Seeded : public Base {
 public:
  Seeded(const ob::SpaceInformationPtr& si, uint32_t seed) : Base(si) {
    this->rng_.setLocalSeed(seed);
  }
};

/** PathSimplifier with its shortcut generator seeded locally. */
class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

/** Valid = clearance >= required; clearance() reports the real clearance (for benchmarks). */
class ClearanceValidityChecker : public ob::StateValidityChecker {
 public:
  ClearanceValidityChecker(const ob::SpaceInformationPtr& si, const ClearanceField* field,
                           double required_m)
      : ob::StateValidityChecker(si), field_(field), required_m_(required_m) {
    specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
  }
  bool isValid(const ob::State* state) const override {
    return field_->ClearanceAtLeast(ToVector(state), required_m_);
  }
  bool isValid(const ob::State* state, double& dist) const override {
    dist = field_->Clearance(ToVector(state));
    return dist >= required_m_;
  }
  double clearance(const ob::State* state) const override {
    return field_->Clearance(ToVector(state));
  }

 private:
  const ClearanceField* field_;
  double required_m_;
};

/** The discrete motion check, plus: z may not decrease from s1 to s2. */
class MonotoneAltitudeMotionValidator : public ob::DiscreteMotionValidator {
 public:
  explicit MonotoneAltitudeMotionValidator(const ob::SpaceInformationPtr& si)
      : ob::DiscreteMotionValidator(si) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (Descends(s1, s2)) {
      invalid_++;
      return false;
    }
    return ob::DiscreteMotionValidator::checkMotion(s1, s2);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    if (Descends(s1, s2)) {
      // Only the first state of a descending motion is known to be reachable.
      if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
      last_valid.second = 0.0;
      invalid_++;
      return false;
    }
    return ob::DiscreteMotionValidator::checkMotion(s1, s2, last_valid);
  }

 private:
  static bool Descends(const ob::State* s1, const ob::State* s2) {
    return ToVector(s2).z() < ToVector(s1).z() - 1e-9;
  }
};

}  // namespace

uint32_t OmplSeed(uint32_t seed, uint32_t stream) {
  const auto out = static_cast<uint32_t>(core::MixSeed(static_cast<uint64_t>(seed) << 32 | stream, 0));
  return out == 0 ? 1u : out;
}

ob::PlannerPtr MakePlanner(const PlannerConfig& config, const ob::SpaceInformationPtr& si,
                           uint32_t seed) {
  switch (config.planner) {
    case PlannerType::kRrtStar: {
      auto planner = std::make_shared<Seeded<og::RRTstar>>(si, seed);
      if (config.range_m > 0) planner->setRange(config.range_m);
      planner->setGoalBias(config.goal_bias);
      return planner;
    }
    case PlannerType::kInformedRrtStar: {
      auto planner = std::make_shared<Seeded<og::InformedRRTstar>>(si, seed);
      if (config.range_m > 0) planner->setRange(config.range_m);
      planner->setGoalBias(config.goal_bias);
      return planner;
    }
    case PlannerType::kPrmStar:
      return std::make_shared<Seeded<og::PRMstar>>(si, seed);
    case PlannerType::kBitStar:
      // BIT*'s default is the k-nearest variant, which OMPL wants named "kBITstar".
      return std::make_shared<og::BITstar>(si, "kBITstar");
  }
  UAVNAV_DEMAND(false, "unknown PlannerType");
  return nullptr;
}

OmplProblem MakeOmplProblem(const PlannerConfig& config, const Eigen::Vector3d& low,
                            const Eigen::Vector3d& high, const ClearanceField* field,
                            double required_m, const Eigen::Vector3d& start,
                            const Eigen::Vector3d& goal, uint32_t seed) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds bounds(3);
  for (int i = 0; i < 3; ++i) {
    bounds.setLow(i, low[i]);
    bounds.setHigh(i, high[i]);
  }
  space->setBounds(bounds);
  // Every sampler OMPL allocates gets its own stream of this query's seed, in allocation order.
  auto sampler_count = std::make_shared<uint32_t>(0);
  space->setStateSamplerAllocator([seed, sampler_count](const ob::StateSpace* s) {
    return std::make_shared<SeededSampler>(s, OmplSeed(seed, 100 + (*sampler_count)++));
  });

  OmplProblem problem;
  problem.si = std::make_shared<ob::SpaceInformation>(space);
  const ob::SpaceInformationPtr& si = problem.si;
  si->setStateValidityChecker(std::make_shared<ClearanceValidityChecker>(si, field, required_m));
  if (config.monotone_altitude) {
    si->setMotionValidator(std::make_shared<MonotoneAltitudeMotionValidator>(si));
  }
  si->setStateValidityCheckingResolution(config.validity_resolution_m / space->getMaximumExtent());
  si->setup();

  problem.pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start_state(space), goal_state(space);
  for (int i = 0; i < 3; ++i) {
    start_state[i] = start[i];
    goal_state[i] = goal[i];
  }
  problem.pdef->setStartAndGoalStates(start_state, goal_state);
  problem.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  return problem;
}

void SimplifyPath(const ob::SpaceInformationPtr& si, uint32_t seed, og::PathGeometric* path) {
  if (path->getStateCount() <= 2) return;
  // Bounded passes of the randomized simplifications (no B-spline smoothing: it turns a few
  // waypoints into hundreds, and the tracker's pure pursuit rounds corners anyway).
  SeededSimplifier simplifier(si, seed);
  for (int pass = 0; pass < 5 && simplifier.reduceVertices(*path); ++pass) {
  }
  simplifier.collapseCloseVertices(*path);
  for (int pass = 0; pass < 5 && simplifier.shortcutPath(*path); ++pass) {
  }
  simplifier.reduceVertices(*path);
}

}  // namespace uavnav::planning::internal
