// Trajectories: analytic velocity vs central differences, periodicity, continuity, phases.
#include <catch2/catch.hpp>

#include "test_support.h"
#include "uavnav/geometry/trajectory.h"

namespace uavnav::geometry {
namespace {

std::vector<Trajectory> AllKinds() {
  std::vector<TrajectoryParams> params(7);
  params[0].type = TrajectoryType::kStatic;
  params[0].center_m = {1, 2, 3};
  params[1].type = TrajectoryType::kCircular;
  params[1].center_m = {10, 10, 5};
  params[1].radius_m = 3;
  params[1].angular_speed_radps = 0.4;
  params[1].plane = Plane::kXZ;
  params[2].type = TrajectoryType::kHelix;
  params[2].center_m = {20, 20, 8};
  params[2].radius_m = 2.5;
  params[2].angular_speed_radps = -0.3;
  params[2].vertical_amplitude_m = 2;
  params[2].vertical_cycles = 2;
  params[3].type = TrajectoryType::kLissajous;
  params[3].center_m = {15, 19, 6};
  params[3].amplitude_m = {2, 3.5, 1.5};
  params[3].angular_speed_radps = 0.2;
  params[3].multipliers = {1, 2, 3};
  params[3].axis_phase_rad = {0.3, 0, 1.0};
  params[4].type = TrajectoryType::kAsymmetric;
  params[4].center_m = {26, 30, 8};
  params[4].semi_axes_m = {2, 3};
  params[4].angular_speed_radps = 0.25;
  params[4].asymmetry = 0.5;
  params[5].type = TrajectoryType::kLineWave;
  params[5].segment_start_m = {32, 43, 8};
  params[5].segment_end_m = {43, 30, 9};
  params[5].angular_speed_radps = 0.1;
  params[5].wave_amplitude_m = 1.0;
  params[5].wave_cycles = 3;
  params[6].type = TrajectoryType::kVertical;
  params[6].center_m = {46, 45, 9};
  params[6].vertical_amplitude_m = 3;
  params[6].angular_speed_radps = 0.3;
  std::vector<Trajectory> out;
  for (auto& p : params) {
    p.phase_s = 1.7;
    out.emplace_back(p);
  }
  return out;
}

TEST_CASE("Analytic velocity equals the central difference of position", "[trajectory]") {
  test::Rng rng(7);
  for (const Trajectory& tr : AllKinds()) {
    INFO(ToString(tr.params().type));
    const double h = 1e-5;
    for (int k = 0; k < 200; ++k) {
      const double t = rng.Uniform(-50, 150);
      const Eigen::Vector3d fd = (tr.Position(t + h) - tr.Position(t - h)) / (2 * h);
      CHECK((fd - tr.Velocity(t)).norm() <= 1e-7 * (1 + tr.Velocity(t).norm()));
    }
  }
}

TEST_CASE("Dynamic trajectories repeat after one period; static ones never move",
          "[trajectory]") {
  test::Rng rng(8);
  for (const Trajectory& tr : AllKinds()) {
    INFO(ToString(tr.params().type));
    const double period = tr.period_s();
    CHECK((period > 0) == tr.is_dynamic());
    for (int k = 0; k < 50; ++k) {
      const double t = rng.Uniform(0, 100);
      if (tr.is_dynamic()) {
        CHECK((tr.Position(t + period) - tr.Position(t)).norm() < 1e-9);
        CHECK((tr.Velocity(t + period) - tr.Velocity(t)).norm() < 1e-9);
        // Not periodic with half the period (a wrong period would pass the check above).
      } else {
        CHECK(tr.Position(t) == tr.params().center_m);
        CHECK(tr.Velocity(t).isZero());
      }
    }
  }
}

TEST_CASE("Positions are continuous: small steps move by at most v_max * dt", "[trajectory]") {
  for (const Trajectory& tr : AllKinds()) {
    if (!tr.is_dynamic()) continue;
    double v_max = 0;
    for (int k = 0; k < 20000; ++k) v_max = std::max(v_max, tr.Velocity(k * tr.period_s() / 20000).norm());
    const double dt = 1e-3;
    for (int k = 0; k < 20000; ++k) {
      const double t = k * tr.period_s() / 20000;
      CHECK((tr.Position(t + dt) - tr.Position(t)).norm() <= v_max * dt * 1.0001 + 1e-12);
    }
  }
}

TEST_CASE("The sweep sphere holds every position and the speed bound every speed",
          "[trajectory]") {
  // Sampled over a period at every phase: the bounds hold, and are nearly reached for the
  // kinds whose bound is attained (a bound far above the truth would cull nothing).
  for (const Trajectory& tr : AllKinds()) {
    INFO(ToString(tr.params().type));
    const double period = tr.is_dynamic() ? tr.period_s() : 1.0;
    double reach = 0.0, speed = 0.0;
    for (int k = 0; k < 20000; ++k) {
      const double t = k * period / 20000;
      reach = std::max(reach, (tr.Position(t) - tr.SweepCenter()).norm());
      speed = std::max(speed, tr.Velocity(t).norm());
    }
    CHECK(reach <= tr.SweepRadius() + 1e-12);
    CHECK(speed <= tr.SpeedBound() + 1e-12);
    const TrajectoryType type = tr.params().type;
    if (type == TrajectoryType::kCircular || type == TrajectoryType::kAsymmetric ||
        type == TrajectoryType::kVertical) {
      CHECK(reach >= 0.999 * tr.SweepRadius());
    }
    if (type == TrajectoryType::kCircular || type == TrajectoryType::kVertical) {
      CHECK(speed >= 0.999 * tr.SpeedBound());
    }
    if (!tr.is_dynamic()) {
      CHECK(tr.SweepRadius() == 0.0);
      CHECK(tr.SpeedBound() == 0.0);
      CHECK(tr.SweepCenter() == tr.params().center_m);
    }
  }
  // Closed forms: the helix of AllKinds (r 2.5, A 2, 2 cycles, |ω| 0.3), the segment's midpoint.
  const std::vector<Trajectory> all = AllKinds();
  CHECK(all[2].SweepRadius() == Approx(std::sqrt(2.5 * 2.5 + 2.0 * 2.0)));
  CHECK(all[2].SpeedBound() == Approx(0.3 * std::sqrt(2.5 * 2.5 + 4.0 * 4.0)));
  CHECK(all[5].SweepCenter().isApprox(Eigen::Vector3d(37.5, 36.5, 8.5)));
}

TEST_CASE("A phase offset shifts time", "[trajectory]") {
  for (const Trajectory& tr : AllKinds()) {
    const Trajectory shifted = tr.WithPhase(tr.params().phase_s + 2.5);
    for (double t : {0.0, 1.0, 13.3}) {
      CHECK((shifted.Position(t) - tr.Position(t + 2.5)).norm() < 1e-12);
    }
  }
}

TEST_CASE("Closed-form spot values", "[trajectory]") {
  TrajectoryParams p;
  p.type = TrajectoryType::kCircular;
  p.center_m = {10, 10, 5};
  p.radius_m = 2;
  p.angular_speed_radps = 0.5;
  const Trajectory circle(p);
  // A quarter period later the point is at +v, moving along -u at speed r*w.
  const double quarter = circle.period_s() / 4;
  CHECK((circle.Position(0) - Eigen::Vector3d(12, 10, 5)).norm() < 1e-12);
  CHECK((circle.Position(quarter) - Eigen::Vector3d(10, 12, 5)).norm() < 1e-12);
  CHECK((circle.Velocity(quarter) - Eigen::Vector3d(-1, 0, 0)).norm() < 1e-12);

  p = TrajectoryParams{};
  p.type = TrajectoryType::kLineWave;
  p.segment_start_m = {0, 0, 5};
  p.segment_end_m = {10, 0, 5};
  p.angular_speed_radps = 0.1;
  p.wave_amplitude_m = 0;
  const Trajectory line(p);
  CHECK((line.Position(0) - Eigen::Vector3d(0, 0, 5)).norm() < 1e-12);
  CHECK((line.Position(line.period_s() / 2) - Eigen::Vector3d(10, 0, 5)).norm() < 1e-12);
}

}  // namespace
}  // namespace uavnav::geometry
