// Clearance queries against closed-form signed distances: >= 10 000 seeded points per shape and
// orientation, inside, outside and near faces, edges, corners and cylinder rims.
#include <catch2/catch.hpp>

#include "test_support.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

using test::Rng;

// A scenario with a single static obstacle at `center`, written as YAML like a user would.
std::shared_ptr<const Scenario> OneObstacle(const std::string& shape_yaml,
                                            const std::string& rpy) {
  const std::string yaml =
      "name: one\nstart: [1, 1, 1]\ngoal: [59, 59, 29]\nstatic_obstacles:\n"
      "  - {name: o, " + shape_yaml + ", position: [30, 30, 15], rpy: " + rpy + "}\n";
  return std::make_shared<const Scenario>(Scenario::FromYaml(yaml, "test"));
}

// A point in the obstacle's local frame near its surface features, or anywhere around it.
Eigen::Vector3d SamplePoint(const Obstacle& o, Rng& rng, double surface_shift) {
  const double kind = rng.Uniform();
  Eigen::Vector3d q;
  if (o.shape.type == ShapeType::kBox) {
    const Eigen::Vector3d h = 0.5 * o.shape.box_size_m;
    for (int i = 0; i < 3; ++i) {
      // Each coordinate at a face plane (shifted) or anywhere: gives faces, edges and corners.
      q[i] = (kind < 0.8 && rng.Coin()) ? rng.Sign() * (h[i] + surface_shift) + rng.SmallOffset()
                                        : rng.Uniform(-1.6, 1.6) * (h[i] + surface_shift);
    }
  } else if (o.shape.type == ShapeType::kCylinder) {
    const double r = o.shape.radius_m, hh = 0.5 * o.shape.height_m;
    const bool at_side = kind < 0.8 && rng.Coin();
    const bool at_cap = kind < 0.8 && rng.Coin();  // both: the rim
    const double rho = at_side ? r + surface_shift + rng.SmallOffset()
                               : rng.Uniform(0.0, 1.6) * (r + surface_shift);
    const double angle = rng.Uniform(0.0, 6.283185307179586);
    const double z = at_cap ? rng.Sign() * (hh + surface_shift) + rng.SmallOffset()
                            : rng.Uniform(-1.6, 1.6) * (hh + surface_shift);
    q = Eigen::Vector3d(std::abs(rho) * std::cos(angle), std::abs(rho) * std::sin(angle), z);
  } else {
    const double r = o.shape.radius_m;
    Eigen::Vector3d dir(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1));
    dir.normalize();
    const double rho = kind < 0.6 ? r + surface_shift + rng.SmallOffset()
                                  : rng.Uniform(0.0, 1.8) * (r + surface_shift);
    q = std::abs(rho) * dir;
  }
  return q;
}

struct Case {
  std::string shape_yaml;
  std::string rpy;
};

void CheckAgainstClosedForm(const Case& c, double uav_radius, uint64_t seed) {
  const auto scenario = OneObstacle(c.shape_yaml, c.rpy);
  const World world(scenario, uav_radius);
  const Obstacle& o = scenario->obstacles()[0];
  const Eigen::Vector3d center(30, 30, 15);
  Rng rng(seed);
  int separated = 0, overlapping = 0;
  double worst_error = 0, worst_surface = 0, worst_point_distance = 0;
  for (int k = 0; k < 12000; ++k) {
    // Half the points near the obstacle surface, half near the UAV-sphere contact shell.
    const double shift = (k % 2 == 0) ? 0.0 : uav_radius;
    const Eigen::Vector3d p = center + o.rotation * SamplePoint(o, rng, shift);
    const double truth = test::TrueSdf(o, center, p) - uav_radius;
    const ObstacleClearance got = world.ClearanceTo(0, p);
    (truth > 0 ? separated : overlapping)++;
    worst_error = std::max(worst_error, std::abs(got.distance_m - truth));
    // The nearest point lies on the surface, at the reported distance from the UAV centre.
    worst_surface = std::max(worst_surface, std::abs(test::TrueSdf(o, center, got.nearest_point)));
    worst_point_distance = std::max(
        worst_point_distance,
        std::abs((p - got.nearest_point).norm() - std::abs(got.distance_m + uav_radius)));
  }
  INFO(c.shape_yaml << " rpy " << c.rpy << " radius " << uav_radius << ": " << separated
                    << " separated, " << overlapping << " overlapping");
  CHECK(separated > 2000);
  CHECK(overlapping > 2000);
  CHECK(worst_error <= 1e-9);
  CHECK(worst_surface <= 1e-9);
  CHECK(worst_point_distance <= 1e-9);
}

const Case kCases[] = {
    {"shape: sphere, radius: 2.0", "[0, 0, 0]"},
    {"shape: sphere, radius: 0.7", "[10, 20, 30]"},
    {"shape: box, size: [4, 2, 6]", "[0, 0, 0]"},
    {"shape: box, size: [4, 2, 6]", "[30, -45, 60]"},
    {"shape: cylinder, radius: 1.5, height: 5", "[0, 0, 0]"},
    {"shape: cylinder, radius: 1.5, height: 5", "[90, 30, -20]"},
};

TEST_CASE("Clearance matches closed-form signed distance for a point", "[clearance]") {
  uint64_t seed = 1;
  for (const Case& c : kCases) CheckAgainstClosedForm(c, 0.0, seed++);
}

TEST_CASE("Clearance matches closed-form signed distance for the UAV sphere", "[clearance]") {
  uint64_t seed = 100;
  for (const Case& c : kCases) CheckAgainstClosedForm(c, 0.3, seed++);
}

TEST_CASE("Exact touching and deep inside give finite answers without aborting", "[clearance]") {
  const auto scenario = OneObstacle("shape: box, size: [2, 2, 2]", "[0, 0, 0]");
  const World world(scenario, 0.5);
  // Sphere of radius 0.5 touching the face x = 31 exactly.
  const ObstacleClearance touch = world.ClearanceTo(0, Eigen::Vector3d(31.5, 30, 15));
  CHECK(touch.distance_m == Approx(0.0).margin(1e-12));
  CHECK((touch.nearest_point - Eigen::Vector3d(31, 30, 15)).norm() < 1e-12);
  // The very centre: depth = half edge + radius.
  const ObstacleClearance centre = world.ClearanceTo(0, Eigen::Vector3d(30, 30, 15));
  CHECK(centre.distance_m == Approx(-1.5).margin(1e-12));
}

TEST_CASE("A negative or non-finite UAV radius is refused", "[clearance]") {
  const auto scenario = OneObstacle("shape: sphere, radius: 1", "[0, 0, 0]");
  REQUIRE_THROWS_WITH(World(scenario, -0.1), Catch::Contains("uav_radius"));
  REQUIRE_THROWS_WITH(World(scenario, NAN), Catch::Contains("must be finite"));
}

}  // namespace
}  // namespace uavnav::geometry
