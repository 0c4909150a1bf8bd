#include "uavnav/geometry/random_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include <Eigen/Core>

#include "layout_rng.h"
#include "uavnav/geometry/config_error.h"

namespace uavnav::geometry {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Every obstacle keeps this far from start and goal wherever it is, metres (≥ DESIGN §2's 4 m).
constexpr double kEndpointRoomM = 6.0;

std::string Number(double v) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.4f", v);
  return text;
}

std::string Vector(const Eigen::Vector3d& v) {
  return "[" + Number(v.x()) + ", " + Number(v.y()) + ", " + Number(v.z()) + "]";
}

void Check(bool ok, const std::string& key, const std::string& rule, double value) {
  if (ok) return;
  std::ostringstream what;
  what << rule << ", got " << value;
  throw ConfigError("RandomMapSpec", key, what.str());
}

}  // namespace

std::string RandomMapYaml(const RandomMapSpec& spec) {
  Check(spec.num_static >= 0, "num_static", "must be >= 0", spec.num_static);
  Check(spec.num_moving >= 0, "num_moving", "must be >= 0", spec.num_moving);
  Check(std::isfinite(spec.side_m) && spec.side_m >= 0, "side_m", "must be >= 0", spec.side_m);
  Check(std::isfinite(spec.height_m) && spec.height_m >= 40, "height_m", "must be >= 40",
        spec.height_m);
  const double side =
      spec.side_m > 0 ? spec.side_m
                      : std::min(1400.0, 500.0 + 900.0 * std::sqrt(spec.num_static / 5000.0));
  Check(std::isfinite(spec.mission_m) && spec.mission_m > 0 && spec.mission_m < 0.9 * side,
        "mission_m", "must be > 0 and < 0.9 of the side", spec.mission_m);
  internal::LayoutRng rng(spec.seed, 0x6d6170);  // "map"
  const Eigen::Vector3d middle(0.5 * side, 0.5 * side, 0.0);
  const double heading = rng.Uniform(0.0, 2 * kPi);
  const Eigen::Vector3d along(std::cos(heading), std::sin(heading), 0.0);
  Eigen::Vector3d start = middle - 0.5 * spec.mission_m * along;
  Eigen::Vector3d goal = middle + 0.5 * spec.mission_m * along;
  start.z() = 8.0;
  goal.z() = 14.0;
  // An obstacle whose every position lies within `reach` of p is kept when no such position
  // comes within the room of an endpoint.
  const auto clear = [&](const Eigen::Vector3d& center, double reach) {
    return (center - start).norm() - reach >= kEndpointRoomM &&
           (center - goal).norm() - reach >= kEndpointRoomM;
  };
  std::ostringstream y;
  y << "name: random_map_" << spec.seed << "\n"
    << "bounds: {min: [0, 0, 0], max: " << Vector(Eigen::Vector3d(side, side, spec.height_m))
    << "}\n"
    << "min_altitude: 0.5\n"
    << "start: " << Vector(start) << "\n"
    << "goal: " << Vector(goal) << "\n"
    << "static_obstacles:\n";
  if (spec.num_static == 0) y << "  []\n";
  for (int k = 0; k < spec.num_static; ++k) {
    const int kind = k % 3;
    for (;;) {
      Eigen::Vector3d c(rng.Uniform(0, side), rng.Uniform(0, side), 0.0);
      std::string shape;
      double reach = 0.0;
      if (kind == 0) {
        const Eigen::Vector3d size(rng.Uniform(2, 14), rng.Uniform(2, 14), rng.Uniform(4, 40));
        c.z() = 0.5 * size.z();
        reach = 0.5 * size.norm();
        shape = "shape: box, size: " + Vector(size) + ", rpy: [0, 0, " +
                Number(rng.Uniform(0, 180)) + "]";
      } else if (kind == 1) {
        const double radius = rng.Uniform(1, 5), height = rng.Uniform(5, 40);
        const bool tilted = rng.Unit() < 0.25;
        const Eigen::Vector3d rpy(tilted ? rng.Uniform(-15, 15) : 0.0,
                                  tilted ? rng.Uniform(-15, 15) : 0.0, 0.0);
        c.z() = 0.5 * height;
        reach = std::hypot(radius, 0.5 * height);
        shape = "shape: cylinder, radius: " + Number(radius) + ", height: " + Number(height) +
                ", rpy: " + Vector(rpy);
      } else {
        const double radius = rng.Uniform(1, 6);
        c.z() = rng.Uniform(3, 35);
        reach = radius;
        shape = "shape: sphere, radius: " + Number(radius);
      }
      if (!clear(c, reach)) continue;
      y << "  - {name: s" << k << ", " << shape << ", position: " << Vector(c) << "}\n";
      break;
    }
  }
  y << "dynamic_obstacles:\n";
  if (spec.num_moving == 0) y << "  []\n";
  static const char* const kKinds[] = {"circular", "helix",     "lissajous",
                                       "asymmetric", "line_wave", "vertical"};
  for (int k = 0; k < spec.num_moving; ++k) {
    const std::string kind = kKinds[k % 6];
    for (;;) {
      const double radius = rng.Uniform(0.5, 2.0);
      const double speed = rng.Uniform(0.4, 1.5);  // peak m/s
      const double size = rng.Uniform(3, 15);      // the motion's extent, metres
      const Eigen::Vector3d c(rng.Uniform(0, side), rng.Uniform(0, side), rng.Uniform(3, 35));
      std::string trajectory;
      double sweep = 0.0;
      if (kind == "circular") {
        const double r = 0.5 * size;
        sweep = r;
        trajectory = "type: circular, center: " + Vector(c) + ", radius: " + Number(r) +
                     ", angular_speed: " + Number(speed / r);
      } else if (kind == "helix") {
        const double r = 0.5 * size, a = rng.Uniform(1, 3);
        sweep = std::hypot(r, a);
        trajectory = "type: helix, center: " + Vector(c) + ", radius: " + Number(r) +
                     ", vertical_amplitude: " + Number(a) +
                     ", angular_speed: " + Number(speed / std::hypot(r, a));
      } else if (kind == "lissajous") {
        const Eigen::Vector3d a(0.5 * size, rng.Uniform(1, 0.5 * size), rng.Uniform(0.5, 2));
        sweep = a.norm();
        trajectory = "type: lissajous, center: " + Vector(c) + ", amplitude: " + Vector(a) +
                     ", multipliers: [1, 2, 1], angular_speed: " +
                     Number(speed / Eigen::Vector3d(a.x(), 2 * a.y(), a.z()).norm());
      } else if (kind == "asymmetric") {
        const double a = 0.5 * size, b = rng.Uniform(1.5, 0.5 * size), k_mod = 0.4;
        sweep = std::max(a, b);
        trajectory = "type: asymmetric, center: " + Vector(c) + ", semi_axes: [" + Number(a) +
                     ", " + Number(b) + "], asymmetry: " + Number(k_mod) +
                     ", angular_speed: " + Number(speed / ((1 + k_mod) * std::max(a, b)));
      } else if (kind == "line_wave") {
        const double w = rng.Uniform(0.5, 2);
        const double direction = rng.Uniform(0, 2 * kPi);
        const Eigen::Vector3d half = 0.5 * size * Eigen::Vector3d(std::cos(direction),
                                                                  std::sin(direction), 0.0);
        sweep = 0.5 * size + w;
        trajectory = "type: line_wave, start: " + Vector(c - half) + ", end: " + Vector(c + half) +
                     ", wave_amplitude: " + Number(w) +
                     ", angular_speed: " + Number(speed / (0.5 * size + w));
      } else {
        const double a = rng.Uniform(1, 0.5 * size);
        sweep = a;
        trajectory = "type: vertical, center: " + Vector(c) + ", amplitude: " + Number(a) +
                     ", angular_speed: " + Number(speed / a);
      }
      // Not through the floor: the sweep sphere stays above the ground.
      if (c.z() - sweep - radius < 0.5 || !clear(c, sweep + radius)) continue;
      y << "  - {name: m" << k << ", shape: sphere, radius: " << Number(radius)
        << ", trajectory: {" << trajectory << "}}\n";
      break;
    }
  }
  y << "episode: {random_phase: true}\n";
  return y.str();
}

std::shared_ptr<const Scenario> RandomMapScenario(const RandomMapSpec& spec) {
  return std::make_shared<const Scenario>(Scenario::FromYaml(
      RandomMapYaml(spec), "random_map_" + std::to_string(spec.seed) + ".yaml"));
}

}  // namespace uavnav::geometry
