#include "ompl_problem.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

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

/**
 * OMPL's discrete motion check (DiscreteMotionValidator: the states at j / n of the motion, j =
 * 1..n, n = the space's validSegmentCount, each valid when ClearanceAtLeast), answering the same
 * for every motion but asking each state only about the obstacles whose bounding sphere comes
 * within the required clearance of the segment (ClearanceField::NearSegment): most motions pass
 * far from most obstacles. Optionally z may not decrease from s1 to s2 (climbing only).
 * Not thread-safe (a scratch list; OMPL's planners here check motions on one thread).
 */
class ClearanceMotionValidator : public ob::MotionValidator {
 public:
  ClearanceMotionValidator(const ob::SpaceInformationPtr& si, const ClearanceField* field,
                           double required_m, bool monotone_altitude)
      : ob::MotionValidator(si),
        space_(si->getStateSpace().get()),
        field_(field),
        required_m_(required_m),
        monotone_altitude_(monotone_altitude) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool valid = !Descends(s1, s2) && Check(s1, s2, nullptr);
    (valid ? valid_ : invalid_)++;
    return valid;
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
    const bool valid = Check(s1, s2, &last_valid);
    (valid ? valid_ : invalid_)++;
    return valid;
  }

 private:
  bool Descends(const ob::State* s1, const ob::State* s2) const {
    return monotone_altitude_ && ToVector(s2).z() < ToVector(s1).z() - 1e-9;
  }

  // The states j / n, j = 1..n (s2 last), in order; on the first invalid one, `last_valid` (if
  // given) gets the state before it, as DiscreteMotionValidator reports it.
  bool Check(const ob::State* s1, const ob::State* s2,
             std::pair<ob::State*, double>* last_valid) const {
    const Eigen::Vector3d a = ToVector(s1), b = ToVector(s2);
    field_->NearSegment(a, b, required_m_, &near_);
    if (near_.empty()) return true;
    const int n = static_cast<int>(std::max(1u, space_->validSegmentCount(s1, s2)));
    // Each state asks only the obstacles that can reach it (ClearanceField::StateReaches).
    field_->StateReaches(a, b, required_m_, n, near_, &reaches_);
    ob::State* test = si_->allocState();
    const int failed = field_->FirstFailingState(n, required_m_, reaches_, &active_, [&](int j) {
      // s2 itself rather than the interpolation at 1, which can round differently.
      if (j == n) return b;
      space_->interpolate(s1, s2, static_cast<double>(j) / n, test);
      return ToVector(test);
    });
    si_->freeState(test);
    const bool valid = failed == 0;
    if (!valid && last_valid != nullptr) {
      last_valid->second = static_cast<double>(failed - 1) / n;
      if (last_valid->first != nullptr) {
        space_->interpolate(s1, s2, last_valid->second, last_valid->first);
      }
    }
    return valid;
  }

  const ob::StateSpace* space_;
  const ClearanceField* field_;
  double required_m_;
  bool monotone_altitude_;
  mutable std::vector<int> near_;
  mutable std::vector<ClearanceField::Reach> reaches_;
  mutable std::vector<int> active_;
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
  si->setMotionValidator(std::make_shared<ClearanceMotionValidator>(si, field, required_m,
                                                                    config.monotone_altitude));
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
