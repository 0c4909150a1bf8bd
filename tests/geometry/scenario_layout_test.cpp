// The default scenarios keep the layout constraints of DESIGN §2 over a full period of every
// trajectory: checked with the test's own closed-form distances.
#include <set>

#include <catch2/catch.hpp>

#include "test_support.h"

namespace uavnav::geometry {
namespace {

double DistanceToSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                         const Eigen::Vector3d& b) {
  const double s = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  return (p - (a + s * (b - a))).norm();
}

void CheckLayout(const std::string& file) {
  INFO(file);
  const auto scenario = test::LoadShared(file);
  const Eigen::Vector3d a = scenario->start(), b = scenario->goal();
  // At least three static obstacles cut the straight start-goal segment.
  int cutting = 0;
  for (int i = 0; i < scenario->num_static(); ++i) {
    const Obstacle& o = scenario->obstacles()[i];
    double best = INFINITY;
    for (int k = 0; k <= 20000; ++k) {
      best = std::min(best, test::TrueSdf(o, o.trajectory.Position(0), a + (b - a) * (k / 20000.0)));
    }
    cutting += best < 0;
  }
  CHECK(cutting >= 3);

  for (const Obstacle& o : scenario->obstacles()) {
    INFO(o.name);
    const double period = o.trajectory.period_s();
    const int n = o.dynamic ? 20000 : 1;
    double line = INFINITY, start = INFINITY, goal = INFINITY, v_max = 0, v_sum = 0;
    for (int k = 0; k < n; ++k) {
      const double t = period * k / n;
      const Eigen::Vector3d c = o.trajectory.Position(t);
      // Speed from positions (not the library's velocity) over 1 ms.
      const double speed = (o.trajectory.Position(t + 1e-3) - c).norm() / 1e-3;
      v_max = std::max(v_max, speed);
      v_sum += speed;
      line = std::min(line, DistanceToSegment(c, a, b));
      start = std::min(start, test::TrueSdf(o, c, a));
      goal = std::min(goal, test::TrueSdf(o, c, b));
    }
    CHECK(start >= 4.0);
    CHECK(goal >= 4.0);
    if (o.dynamic) {
      CHECK(period > 0);
      CHECK(line <= 3.0);
      CHECK(v_max >= 0.4);
      CHECK(v_max <= 1.5);
      CHECK(v_sum / n >= 0.4);  // mean speed: no obstacle that mostly stands still
      CHECK(o.shape.BoundingRadius() >= 1.0);
      CHECK(o.shape.BoundingRadius() <= 2.0);
    }
  }
}

TEST_CASE("paper_test.yaml keeps the layout constraints", "[scenario][layout]") {
  CheckLayout("configs/scenarios/paper_test.yaml");
}

TEST_CASE("paper_train.yaml keeps the layout constraints", "[scenario][layout]") {
  CheckLayout("configs/scenarios/paper_train.yaml");
}

TEST_CASE("The eight dynamic obstacles cover the paper's motion kinds", "[scenario][layout]") {
  const auto scenario = test::LoadShared("configs/scenarios/paper_test.yaml");
  std::set<TrajectoryType> kinds;
  for (const Obstacle& o : scenario->obstacles()) {
    if (o.dynamic) kinds.insert(o.trajectory.params().type);
  }
  for (TrajectoryType k : {TrajectoryType::kCircular, TrajectoryType::kHelix,
                           TrajectoryType::kLissajous, TrajectoryType::kAsymmetric,
                           TrajectoryType::kLineWave, TrajectoryType::kVertical}) {
    CHECK(kinds.count(k) == 1);
  }
}

}  // namespace
}  // namespace uavnav::geometry
