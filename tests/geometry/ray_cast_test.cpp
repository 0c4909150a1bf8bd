// Ray casting against closed forms (known hits on spheres, boxes, cylinders, rotated ones,
// grazing rays, misses, origins inside, range clipping) and against an independent brute-force
// march: sphere tracing with the World's FCL clearance on random scenes with fixed seeds.
#include <catch2/catch.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "test_support.h"
#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using test::Rng;

constexpr double kPi = 3.14159265358979323846;
const Eigen::Vector3d kX = Eigen::Vector3d::UnitX();
const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
const Eigen::Vector3d kZ = Eigen::Vector3d::UnitZ();

Obstacle Sphere(double r) {
  Obstacle o;
  o.shape.type = ShapeType::kSphere;
  o.shape.radius_m = r;
  return o;
}
Obstacle Box(double sx, double sy, double sz, const Eigen::Matrix3d& rotation =
                                                   Eigen::Matrix3d::Identity()) {
  Obstacle o;
  o.shape.type = ShapeType::kBox;
  o.shape.box_size_m = Eigen::Vector3d(sx, sy, sz);
  o.rotation = rotation;
  return o;
}
Obstacle Cylinder(double r, double h, const Eigen::Matrix3d& rotation =
                                          Eigen::Matrix3d::Identity()) {
  Obstacle o;
  o.shape.type = ShapeType::kCylinder;
  o.shape.radius_m = r;
  o.shape.height_m = h;
  o.rotation = rotation;
  return o;
}
double Deg(double degrees) { return degrees * kPi / 180.0; }

TEST_CASE("Rays hit spheres at the closed-form distance", "[rays]") {
  const Obstacle s = Sphere(2.0);
  const Eigen::Vector3d c(10, 0, 0);
  // Head-on: the near pole.
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d::Zero(), kX, 100) == Approx(8.0).margin(1e-12));
  // Offset by 1 from the axis: t = 10 − sqrt(4 − 1).
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d(0, 1, 0), kX, 100) ==
        Approx(10.0 - std::sqrt(3.0)).margin(1e-12));
  // An oblique ray from (10, −6, 0) up a 45° line toward the centre: hits at 6√2 − 2.
  const Eigen::Vector3d d(0, 1 / std::sqrt(2.0), 1 / std::sqrt(2.0));
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d(10, -6, -6), d, 100) ==
        Approx(6 * std::sqrt(2.0) - 2).margin(1e-12));
  // Behind the origin, or off to the side: misses read the range.
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d::Zero(), -kX, 100) == 100.0);
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d(0, 2.5, 0), kX, 100) == 100.0);
  // Clipped to the range.
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d::Zero(), kX, 5.0) == 5.0);
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d::Zero(), kX, 8.0 + 1e-9) ==
        Approx(8.0).margin(1e-12));
  // Infinite range: a miss is +inf.
  CHECK(std::isinf(RayCastObstacle(s, c, Eigen::Vector3d::Zero(), kY,
                                   std::numeric_limits<double>::infinity())));
}

TEST_CASE("Grazing rays: a tangent hits at the touching point, just beside it misses", "[rays]") {
  const Obstacle s = Sphere(1.0);
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  // b² − c is exactly 0: the tangent point (0, 1, 0) at t = 5.
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d(-5, 1, 0), kX, 100) == 5.0);
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d(-5, 1 + 1e-9, 0), kX, 100) == 100.0);
  CHECK(RayCastObstacle(s, c, Eigen::Vector3d(-5, 1 - 1e-9, 0), kX, 100) ==
        Approx(5.0).margin(1e-4));

  // A ray along a box face (y = +1 plane) touches it over the face: the first point is hit.
  const Obstacle b = Box(2, 2, 2);
  CHECK(RayCastObstacle(b, c, Eigen::Vector3d(-5, 1, 0), kX, 100) == 4.0);
  CHECK(RayCastObstacle(b, c, Eigen::Vector3d(-5, 1 + 1e-12, 0), kX, 100) == 100.0);
  // Along an edge (y = z = 1).
  CHECK(RayCastObstacle(b, c, Eigen::Vector3d(-5, 1, 1), kX, 100) == 4.0);
  CHECK(RayCastObstacle(b, c, Eigen::Vector3d(-5, 1, 1 + 1e-12), kX, 100) == 100.0);

  // A cylinder r = 1, h = 2: tangent to the side, along the top cap's plane, the rim.
  const Obstacle cyl = Cylinder(1, 2);
  CHECK(RayCastObstacle(cyl, c, Eigen::Vector3d(-5, 1, 0), kX, 100) == 5.0);
  CHECK(RayCastObstacle(cyl, c, Eigen::Vector3d(-5, 1 + 1e-9, 0), kX, 100) == 100.0);
  CHECK(RayCastObstacle(cyl, c, Eigen::Vector3d(-5, 0, 1), kX, 100) == 4.0);
  CHECK(RayCastObstacle(cyl, c, Eigen::Vector3d(-5, 0, 1 + 1e-12), kX, 100) == 100.0);
}

TEST_CASE("An origin inside or on the surface reads 0", "[rays]") {
  const Eigen::Vector3d c(3, 4, 5);
  for (const Obstacle& o : {Sphere(2), Box(2, 4, 6, RotationFromRpy(0.3, 0.2, 0.1)),
                            Cylinder(1.5, 3, RotationFromRpy(Deg(90), 0, 0))}) {
    for (const Eigen::Vector3d& d : {kX, Eigen::Vector3d(-kY), kZ}) {
      CHECK(RayCastObstacle(o, c, c, d, 10) == 0.0);
      CHECK(RayCastObstacle(o, c, c + 0.5 * d, d, 10) == 0.0);
    }
  }
  // Exactly on the surface, heading out or in.
  CHECK(RayCastObstacle(Sphere(2), c, c + Eigen::Vector3d(2, 0, 0), kX, 10) == 0.0);
  CHECK(RayCastObstacle(Box(2, 2, 2), c, c + Eigen::Vector3d(1, 0, 0), -kX, 10) == 0.0);
  CHECK(RayCastObstacle(Cylinder(1, 2), c, c + Eigen::Vector3d(0, 0, 1), kZ, 10) == 0.0);
}

TEST_CASE("Boxes: the slab method in the box's rotated frame", "[rays]") {
  const Eigen::Vector3d c(20, 0, 0);
  // Axis-aligned, 4 m deep in x: the near face at x = 18.
  CHECK(RayCastObstacle(Box(4, 2, 2), c, Eigen::Vector3d::Zero(), kX, 50) == 18.0);
  // Yawed 45°: a 2×2×2 cube shows its vertical edge to the ray, at 20 − √2.
  const Obstacle yawed = Box(2, 2, 2, RotationFromRpy(0, 0, Deg(45)));
  CHECK(RayCastObstacle(yawed, c, Eigen::Vector3d::Zero(), kX, 50) ==
        Approx(20 - std::sqrt(2.0)).margin(1e-12));
  // Yawed 45° and offset in y by 0.5: the face x' + y' = √2 (local), i.e. x = 20 − √2 + 0.5.
  CHECK(RayCastObstacle(yawed, c, Eigen::Vector3d(0, 0.5, 0), kX, 50) ==
        Approx(20 - std::sqrt(2.0) + 0.5).margin(1e-12));
  // A long thin box (10 × 1 × 1) yawed 90°: its long side lies along y, so the ray at y = 4
  // hits its face x = 19.5 and the ray at y = 5.5 passes beyond its end.
  const Obstacle turned = Box(10, 1, 1, RotationFromRpy(0, 0, Deg(90)));
  CHECK(RayCastObstacle(turned, c, Eigen::Vector3d(0, 4, 0), kX, 50) ==
        Approx(19.5).margin(1e-12));
  CHECK(RayCastObstacle(turned, c, Eigen::Vector3d(0, 5.5, 0), kX, 50) == 50.0);
  // Pitched 90° about y: the local x (length 10) points along −z; from below at x = 20.
  const Obstacle pitched = Box(10, 1, 1, RotationFromRpy(0, Deg(90), 0));
  CHECK(RayCastObstacle(pitched, c, Eigen::Vector3d(20, 0, -20), kZ, 50) ==
        Approx(15.0).margin(1e-12));
}

TEST_CASE("Cylinders: lateral surface in the local frame and both caps", "[rays]") {
  const Obstacle upright = Cylinder(2, 6);
  const Eigen::Vector3d c(0, 0, 0);
  // Side from −x, offset 1 in y: x = −√3.
  CHECK(RayCastObstacle(upright, c, Eigen::Vector3d(-10, 1, 0), kX, 50) ==
        Approx(10 - std::sqrt(3.0)).margin(1e-12));
  // Bottom cap from below, top cap from above.
  CHECK(RayCastObstacle(upright, c, Eigen::Vector3d(0.5, 0.5, -10), kZ, 50) ==
        Approx(7.0).margin(1e-12));
  CHECK(RayCastObstacle(upright, c, Eigen::Vector3d(0.5, 0.5, 10), -kZ, 50) ==
        Approx(7.0).margin(1e-12));
  // Side ray above the top: a miss; a 45° ray that enters through the top cap.
  CHECK(RayCastObstacle(upright, c, Eigen::Vector3d(-10, 0, 3.5), kX, 50) == 50.0);
  const Eigen::Vector3d down45 = Eigen::Vector3d(1, 0, -1).normalized();
  // From (−1, 0, 5): reaches z = 3 at x = 1, inside the cap disc: t = 2√2.
  CHECK(RayCastObstacle(upright, c, Eigen::Vector3d(-1, 0, 5), down45, 50) ==
        Approx(2 * std::sqrt(2.0)).margin(1e-12));
  // From (−5, 0, 5): reaches z = 3 at x = −3 (outside the disc), the side x = −2 at z = 2.
  CHECK(RayCastObstacle(upright, c, Eigen::Vector3d(-5, 0, 5), down45, 50) ==
        Approx(3 * std::sqrt(2.0)).margin(1e-12));
  // Rolled 90° about x: the axis lies along −y; from −y the ray meets the cap at y = −3.
  const Obstacle lying = Cylinder(2, 6, RotationFromRpy(Deg(90), 0, 0));
  CHECK(RayCastObstacle(lying, c, Eigen::Vector3d(0, -10, 1), kY, 50) ==
        Approx(7.0).margin(1e-12));
  // ... and from −x at height 1 its curved side: x = −√3.
  CHECK(RayCastObstacle(lying, c, Eigen::Vector3d(-10, 2, 1), kX, 50) ==
        Approx(10 - std::sqrt(3.0)).margin(1e-12));
  // Parallel to the axis, outside the radius: a miss.
  CHECK(RayCastObstacle(upright, c, Eigen::Vector3d(2.5, 0, -10), kZ, 50) == 50.0);
}

TEST_CASE("The flight volume from inside: walls, ceiling and floor", "[rays]") {
  const Eigen::Vector3d lo(0, 0, 0.5), hi(60, 60, 30);
  const Eigen::Vector3d p(10, 20, 5);
  CHECK(RayCastBoxInterior(lo, hi, p, kX, 100) == 50.0);
  CHECK(RayCastBoxInterior(lo, hi, p, -kX, 100) == 10.0);
  CHECK(RayCastBoxInterior(lo, hi, p, -kZ, 100) == 4.5);
  CHECK(RayCastBoxInterior(lo, hi, p, kZ, 15) == 15.0);  // clipped
  const Eigen::Vector3d d = Eigen::Vector3d(-1, -1, 0).normalized();
  CHECK(RayCastBoxInterior(lo, hi, p, d, 100) == Approx(10 * std::sqrt(2.0)).margin(1e-12));
  CHECK(RayCastBoxInterior(lo, hi, Eigen::Vector3d(10, 20, 0.4), kX, 100) == 0.0);  // outside
  CHECK(RayCastBoxInterior(lo, hi, Eigen::Vector3d(10, 20, 0.5), -kZ, 100) == 0.0);  // on it
}

TEST_CASE("Bad rays are refused", "[rays]") {
  const Obstacle s = Sphere(1);
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  CHECK_THROWS_WITH(RayCastObstacle(s, c, c, Eigen::Vector3d(1, 1, 0), 10),
                    "RayCastObstacle: direction must be a finite unit vector");
  CHECK_THROWS_WITH(RayCastObstacle(s, c, Eigen::Vector3d(NAN, 0, 0), kX, 10),
                    "RayCastObstacle: origin must be finite");
  CHECK_THROWS_WITH(RayCastObstacle(s, c, c, kX, 0.0),
                    "RayCastObstacle: max_range must be > 0, got 0");
  CHECK_THROWS_WITH(RayCastBoxInterior(Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 1), c, kX,
                                       10),
                    "RayCastBoxInterior: the box needs finite lo <= hi");
  RayScene scene;
  double out[1];
  CHECK_THROWS_AS(scene.CastMany(c, {Eigen::Vector3d(0, 0, 2)}, 10, out), std::invalid_argument);
}

// A random scene: static spheres, boxes and cylinders with random orientations in the middle
// of the world, and two moving obstacles; as a user would write it.
std::shared_ptr<const Scenario> RandomScene(uint64_t seed) {
  Rng rng(seed);
  std::ostringstream y;
  y.precision(17);
  y << "name: random\nstart: [1, 1, 1]\ngoal: [59, 59, 29]\nstatic_obstacles:\n";
  const char* kinds[] = {"sphere", "box", "cylinder"};
  for (int i = 0; i < 9; ++i) {
    const int kind = i % 3;
    y << "  - {name: s" << i << ", shape: " << kinds[kind] << ", ";
    if (kind == 0) y << "radius: " << rng.Uniform(0.5, 4);
    if (kind == 1) {
      y << "size: [" << rng.Uniform(0.5, 8) << ", " << rng.Uniform(0.5, 8) << ", "
        << rng.Uniform(0.5, 8) << "]";
    }
    if (kind == 2) y << "radius: " << rng.Uniform(0.5, 4) << ", height: " << rng.Uniform(1, 12);
    y << ", position: [" << rng.Uniform(15, 45) << ", " << rng.Uniform(15, 45) << ", "
      << rng.Uniform(5, 25) << "], rpy: [" << rng.Uniform(-180, 180) << ", "
      << rng.Uniform(-90, 90) << ", " << rng.Uniform(-180, 180) << "]}\n";
  }
  y << "dynamic_obstacles:\n"
       "  - {name: d0, shape: sphere, radius: 2, trajectory: {type: circular, center: [30, 30, "
       "15], radius: 5, angular_speed: 0.3}}\n"
       "  - {name: d1, shape: box, size: [3, 2, 1], trajectory: {type: vertical, center: [25, "
       "35, 15], amplitude: 4, angular_speed: 0.2}}\n";
  return std::make_shared<const Scenario>(Scenario::FromYaml(y.str(), "random"));
}

// Sphere tracing with the World's point clearance (FCL; analytic inside) over the obstacles of
// `world` at its time, restricted to the given set: step by the clearance until it is < 1e-6.
double March(const World& world, bool static_only, const Eigen::Vector3d& origin,
             const Eigen::Vector3d& d, double max_range) {
  const auto& obstacles = world.scenario().obstacles();
  double t = 0.0;
  for (int iteration = 0; iteration < 1000000; ++iteration) {
    const Eigen::Vector3d p = origin + t * d;
    double clearance = std::numeric_limits<double>::infinity();
    for (int i : world.active()) {
      if (static_only && obstacles[i].dynamic) continue;
      clearance = std::min(clearance, world.ClearanceTo(i, p).distance_m);
    }
    if (clearance < 1e-6) return std::max(t, 0.0);
    t += clearance;
    if (t >= max_range) return max_range;
  }
  FAIL("the march did not converge");
  return 0.0;
}

TEST_CASE("Ray casts agree with a brute-force march on random scenes", "[rays]") {
  constexpr double kRange = 40.0;
  int hits = 0, misses = 0, inside = 0;
  double worst = 0.0;
  for (uint64_t seed = 1; seed <= 6; ++seed) {
    const auto scenario = RandomScene(seed);
    World world(scenario, 0.0);  // point clearance
    world.SetTime(3.7 * static_cast<double>(seed));
    const RayScene scene_static = RayScene::FromWorld(world, RayTargets::kStatic);
    const RayScene scene_all = RayScene::FromWorld(world, RayTargets::kAll);
    REQUIRE(scene_static.size() == 9);
    REQUIRE(scene_all.size() == 11);
    Rng rng(1000 + seed);
    for (int k = 0; k < 400; ++k) {
      const Eigen::Vector3d origin(rng.Uniform(5, 55), rng.Uniform(5, 55), rng.Uniform(1, 29));
      Eigen::Vector3d d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
      if (k % 4 < 2) {
        // Half the rays aim near an obstacle (within its bounding radius of its centre), so
        // that hits, grazes and misses close to surfaces are all common.
        const int i = world.active()[k % world.active().size()];
        const double reach = scenario->obstacles()[i].shape.BoundingRadius();
        d = world.ObstaclePosition(i) + reach * d - origin;
      }
      d.normalize();
      const bool static_only = (k % 2 == 0);
      const RayTargets targets = static_only ? RayTargets::kStatic : RayTargets::kAll;
      const double got = RayCast(world, origin, d, kRange, targets);
      const double truth = March(world, static_only, origin, d, kRange);
      // The march stops within 1e-6 of the surface, along a ray that may meet it obliquely;
      // it approaches from below, so it never reads beyond the true hit.
      CHECK(got == Approx(truth).margin(1e-4));
      CHECK(truth <= got + 1e-9);
      worst = std::max(worst, std::abs(got - truth));
      (got == 0.0 ? inside : got < kRange ? hits : misses)++;
      // The prepared scene answers bit-for-bit the same.
      const RayScene& scene = static_only ? scene_static : scene_all;
      CHECK(scene.Cast(origin, d, kRange) == got);
      double many = -1.0;
      scene.CastMany(origin, {d}, kRange, &many);
      CHECK(many == got);
    }
  }
  INFO("hits " << hits << ", misses " << misses << ", inside " << inside << ", worst " << worst);
  // The scenes exercise all three cases.
  CHECK(hits > 600);
  CHECK(misses > 200);
  CHECK(inside > 10);
}

TEST_CASE("CastMany skips only shapes out of range", "[rays]") {
  RayScene scene;
  scene.Add(Sphere(1), Eigen::Vector3d(20, 0, 0));
  scene.Add(Box(2, 2, 2), Eigen::Vector3d(0, 5, 0));
  const std::vector<Eigen::Vector3d> dirs = {kX, kY, -kX};
  double out[3];
  scene.CastMany(Eigen::Vector3d::Zero(), dirs, 19.0, out);  // the sphere's near pole at 19
  CHECK(out[0] == 19.0);
  CHECK(out[1] == 4.0);
  CHECK(out[2] == 19.0);
  scene.CastMany(Eigen::Vector3d::Zero(), dirs, 19.5, out);
  CHECK(out[0] == 19.0);
  scene.CastMany(Eigen::Vector3d::Zero(), dirs, 3.0, out);
  CHECK(out[1] == 3.0);
}

}  // namespace
}  // namespace uavnav::geometry
