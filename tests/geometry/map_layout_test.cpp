// Whole-area maps in the layout generator (geometry/layout_map.h): every mission of a map flies
// the same area and obstacles, maps of another index or stream differ, each feature kind has
// the shape and sizes its keys give (checked on the parts with the test's own geometry), the
// features' footprints keep their spacing, the missions go every way and keep every
// constraint, exports load back bit-identical, and every bad key is a keyed error.
#include <catch2/catch.hpp>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "layout_checks.h"
#include "test_support.h"
#include "uavnav/geometry/config_error.h"
#include "uavnav/geometry/layout.h"
#include "uavnav/geometry/layout_map.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::geometry {
namespace {

const LayoutPathCheck& kAccept = test::kAcceptAnyPath;

const char* kMaps = R"(
name: maps
bounds: {min: [0, 0, 0], max: [120, 110, 40]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [30, 30, 10]
episode: {random_phase: true}
layout:
  seed: 7
  episodes_per_layout: 2
  max_attempts: 400
  area: {size_min: [80, 70, 25], size_max: [120, 110, 40]}
  mission: {distance: [20, 100], altitude: [2, 20], margin: 5}
  map:
    missions_per_map: 5
    spacing: 3
    forests: {count: [1, 2], radius: [8, 12], pillars: [5, 9], pillar_radius: [0.5, 1.5],
              height: [15, 45], gap: 5}
    walls: {count: 1, length: [25, 40], thickness: [0.6, 1.2], height: [10, 45], gaps: [1, 3],
            gap_width: [6, 8]}
    pockets: {count: 1, width: [8, 12], depth: [8, 12], thickness: [0.6, 1.0], height: [10, 40]}
    dead_ends: {per_ha: [0.5, 1.0], width: [6, 8], depth: [15, 20], thickness: [0.6, 1.0],
                height: [12, 40]}
    overhangs: {count: 1, length: [12, 20], reach: [8, 12], thickness: [1, 2], altitude: [5, 10]}
    ceilings: {count: 1, length: [15, 25], width: [12, 20], clearance: [5, 9]}
  corridor: {along: [0.15, 0.85], half_width: 5, vertical: [-1, 1]}
  dynamic:
    per_100m: [4, 6]
    shapes:
      sphere: {radius: [1.0, 1.8]}
    trajectories:
      circular: {speed: [0.4, 1.5], radius: [2.0, 3.5], planes: [xy, xz]}
      vertical: {speed: [0.4, 1.5], amplitude: [2, 3.5]}
  constraints: {cutting_static: 1, dynamic_line_distance: 3, endpoint_clearance: 4,
                safety_distance: 2, uav_radius: 0.3, descent: true, samples_per_period: 400}
)";

std::shared_ptr<const Scenario> Generator(const std::string& text = kMaps) {
  return std::make_shared<const Scenario>(Scenario::FromYaml(text, "maps.yaml"));
}

// The map's obstacles (named after their feature) as YAML-free text: name, shape, centre.
std::string MapText(const Scenario& s) {
  std::string out;
  for (const Obstacle& o : s.obstacles()) {
    if (o.dynamic || o.name[0] == 's') continue;
    const Eigen::Vector3d c = o.trajectory.Position(0);
    out += o.name + " " + ToString(o.shape.type) + " " + std::to_string(c.x()) + " " +
           std::to_string(c.y()) + " " + std::to_string(c.z()) + "\n";
  }
  return out;
}

// The feature an obstacle belongs to: "wall1_2" -> "wall1", "dead_end0_left" -> "dead_end0",
// "ceiling0" -> "ceiling0"; "" for a mission's obstacle (s<k>_..., d<k>_...).
std::string Feature(const Obstacle& o) {
  if (o.dynamic || o.name[0] == 's') return "";
  const size_t digit = o.name.find_first_of("0123456789");
  const size_t cut = o.name.find('_', digit);
  return cut == std::string::npos ? o.name : o.name.substr(0, cut);
}

// The kind of a feature name: "dead_end0" -> "dead_end".
std::string Kind(const std::string& feature) {
  return feature.substr(0, feature.find_first_of("0123456789"));
}

std::map<std::string, std::vector<const Obstacle*>> Features(const Scenario& s) {
  std::map<std::string, std::vector<const Obstacle*>> out;
  for (const Obstacle& o : s.obstacles()) {
    if (!Feature(o).empty()) out[Feature(o)].push_back(&o);
  }
  return out;
}

Eigen::Vector3d Center(const Obstacle& o) { return o.trajectory.Position(0); }

// A box's local x axis in the world (its yaw).
Eigen::Vector3d AxisX(const Obstacle& o) { return o.rotation.col(0); }

// 2D signed distance from q to an obstacle's footprint (a turned rectangle or a disc).
double FootprintSdf(const Obstacle& o, const Eigen::Vector2d& q) {
  const Eigen::Vector2d c = Center(o).head<2>();
  if (o.shape.type != ShapeType::kBox) return (q - c).norm() - o.shape.radius_m;
  const Eigen::Vector2d u = AxisX(o).head<2>().normalized(), v(-u.y(), u.x());
  const Eigen::Vector2d local((q - c).dot(u), (q - c).dot(v));
  const Eigen::Vector2d e = local.cwiseAbs() - 0.5 * o.shape.box_size_m.head<2>();
  return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
}

// Points on an obstacle's footprint outline, every `step` metres or closer.
std::vector<Eigen::Vector2d> Outline(const Obstacle& o, double step) {
  std::vector<Eigen::Vector2d> out;
  const Eigen::Vector2d c = Center(o).head<2>();
  if (o.shape.type != ShapeType::kBox) {
    const int n = static_cast<int>(std::ceil(6.3 * o.shape.radius_m / step)) + 8;
    for (int k = 0; k < n; ++k) {
      const double a = 6.283185307179586 * k / n;
      out.push_back(c + o.shape.radius_m * Eigen::Vector2d(std::cos(a), std::sin(a)));
    }
    return out;
  }
  const Eigen::Vector2d u = AxisX(o).head<2>().normalized(), v(-u.y(), u.x());
  const Eigen::Vector2d half = 0.5 * o.shape.box_size_m.head<2>();
  const Eigen::Vector2d corners[4] = {
      c + half.x() * u + half.y() * v, c - half.x() * u + half.y() * v,
      c - half.x() * u - half.y() * v, c + half.x() * u - half.y() * v};
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d a = corners[k], b = corners[(k + 1) % 4];
    const int n = static_cast<int>(std::ceil((b - a).norm() / step)) + 1;
    for (int j = 0; j < n; ++j) out.push_back(a + (b - a) * (double(j) / n));
  }
  return out;
}

TEST_CASE("Every mission of a map flies the same map; the next map is another", "[layout][map]") {
  const auto gen = Generator();
  REQUIRE(gen->layout()->map);
  CHECK(MapIndex(*gen->layout(), 4) == 0);
  CHECK(MapIndex(*gen->layout(), 5) == 1);
  CHECK(MapIndex(*gen->layout(), 12) == 2);
  const auto first = SampleLayout(*gen, 0, kAccept);
  std::set<std::vector<double>> starts;
  for (uint64_t i = 0; i < 5; ++i) {
    const auto s = SampleLayout(*gen, i, kAccept);
    INFO("layout " << i);
    CHECK(MapText(*s) == MapText(*first));
    CHECK(s->bounds_max() == first->bounds_max());
    starts.insert({s->start().x(), s->start().y(), s->start().z()});
    CHECK(ScenarioToYaml(*SampleLayout(*gen, i, kAccept)) == ScenarioToYaml(*s));
  }
  CHECK(starts.size() == 5);  // five missions
  CHECK(!MapText(*first).empty());
  const auto next = SampleLayout(*gen, 5, kAccept);
  CHECK(MapText(*next) != MapText(*first));
  CHECK(next->bounds_max() != first->bounds_max());
  const auto other = Generator(test::Edit(kMaps, "seed: 7", "seed: 8"));
  CHECK(MapText(*SampleLayout(*other, 0, kAccept)) != MapText(*first));
}

TEST_CASE("Map features have the shapes and sizes their keys give", "[layout][map]") {
  const auto gen = Generator();
  std::map<std::string, int> kinds;
  for (uint64_t m = 0; m < 40; ++m) {
    const auto s = SampleLayout(*gen, 5 * m, kAccept);
    const double floor = s->bounds_min().z(), top = s->bounds_max().z();
    const Eigen::Vector3d size = s->bounds_max() - s->bounds_min();
    INFO(s->name());
    int dead_ends = 0;
    for (const auto& [feature, parts] : Features(*s)) {
      INFO(feature);
      const std::string kind = Kind(feature);
      ++kinds[kind];
      dead_ends += kind == "dead_end";
      // Every part stands on the floor, except slabs and ceilings, which hang above it.
      for (const Obstacle* o : parts) {
        const double h =
            o->shape.type == ShapeType::kBox ? o->shape.box_size_m.z() : o->shape.height_m;
        const double bottom = Center(*o).z() - 0.5 * h;
        if (kind != "ceiling" && o->name.find("slab") == std::string::npos) {
          CHECK(bottom == Approx(floor).margin(1e-9));
        }
        CHECK(Center(*o).x() >= s->bounds_min().x() - 60);
      }
      if (kind == "forest") {
        CHECK(parts.size() >= 1);
        CHECK(parts.size() <= 9);
        for (size_t i = 0; i < parts.size(); ++i) {
          const Obstacle& p = *parts[i];
          CHECK(p.shape.type == ShapeType::kCylinder);
          CHECK(p.shape.radius_m >= 0.5);
          CHECK(p.shape.radius_m <= 1.5);
          CHECK(p.shape.height_m >= 15);
          CHECK(p.shape.height_m <= 45);
          for (size_t j = 0; j < i; ++j) {
            const Obstacle& q = *parts[j];
            const double axes = (Center(p) - Center(q)).head<2>().norm();
            CHECK(axes - p.shape.radius_m - q.shape.radius_m >= 5 - 1e-9);  // the gap
            CHECK(axes <= 2 * 12 + 1e-9);                                   // one disc
          }
        }
      } else if (kind == "wall") {
        // 2-4 collinear pieces of one thickness and height, 6-8 m openings between them.
        REQUIRE(parts.size() >= 2);
        CHECK(parts.size() <= 4);
        const Eigen::Vector3d u = AxisX(*parts[0]);
        double length = 0;
        for (size_t i = 0; i < parts.size(); ++i) {
          const Obstacle& p = *parts[i];
          CHECK((AxisX(p) - u).norm() < 1e-12);
          CHECK(p.shape.box_size_m.y() == parts[0]->shape.box_size_m.y());
          CHECK(p.shape.box_size_m.z() == parts[0]->shape.box_size_m.z());
          const Eigen::Vector3d off = Center(p) - Center(*parts[0]);
          CHECK((off - off.dot(u) * u).norm() < 1e-9);  // on the wall's line
          length += p.shape.box_size_m.x();
          if (i > 0) {
            const Obstacle& q = *parts[i - 1];
            const double gap = (Center(p) - Center(q)).dot(u) - 0.5 * p.shape.box_size_m.x() -
                               0.5 * q.shape.box_size_m.x();
            CHECK(gap >= 6 - 1e-9);
            CHECK(gap <= 8 + 1e-9);
            length += gap;
          }
        }
        CHECK(length >= 25 - 1e-9);
        CHECK(length <= 40 + 1e-9);
        CHECK(parts[0]->shape.box_size_m.y() >= 0.6);
        CHECK(parts[0]->shape.box_size_m.y() <= 1.2);
      } else if (kind == "pocket" || kind == "dead_end") {
        REQUIRE(parts.size() == 3);
        const Obstacle &back = *parts[0], &left = *parts[1], &right = *parts[2];
        CHECK(back.name.find("back") != std::string::npos);
        const double t = left.shape.box_size_m.y();
        const double width = (Center(left) - Center(right)).norm() - t;
        const double depth = left.shape.box_size_m.x();
        const bool pocket = kind == "pocket";
        CHECK(width >= (pocket ? 8 : 6) - 1e-9);
        CHECK(width <= (pocket ? 12 : 8) + 1e-9);
        CHECK(depth >= (pocket ? 8 : 15) - 1e-9);
        CHECK(depth <= (pocket ? 12 : 20) + 1e-9);
        CHECK(back.shape.box_size_m.y() == Approx(width + 2 * t).epsilon(1e-12));
        // The back wall closes the side walls' -x ends: open towards +x only.
        const Eigen::Vector3d u = AxisX(back);
        CHECK((Center(left) - Center(back)).dot(u) ==
              Approx(0.5 * depth + 0.5 * back.shape.box_size_m.x()).epsilon(1e-9));
      } else if (kind == "overhang") {
        REQUIRE(parts.size() == 2);
        const Obstacle &slab = *parts[0], &wall = *parts[1];
        const double underside = Center(slab).z() - 0.5 * slab.shape.box_size_m.z() - floor;
        CHECK(underside >= 5 - 1e-9);
        CHECK(underside <= 10 + 1e-9);
        CHECK(wall.shape.box_size_m.z() == Approx(underside).epsilon(1e-12));  // carries it
        CHECK(slab.shape.box_size_m.y() >= 12 - 1e-9);
        CHECK(slab.shape.box_size_m.y() <= 20 + 1e-9);
      } else if (kind == "ceiling") {
        REQUIRE(parts.size() == 1);
        const Obstacle& c = *parts[0];
        const double underside = Center(c).z() - 0.5 * c.shape.box_size_m.z() - floor;
        CHECK(underside >= 5 - 1e-9);
        CHECK(underside <= 9 + 1e-9);
        CHECK(Center(c).z() + 0.5 * c.shape.box_size_m.z() == Approx(top).epsilon(1e-12));
      } else {
        FAIL("unknown feature " << feature);
      }
    }
    // per_ha: between floor(0.5 A) and ceil(1.0 A) on A hectares (none is dropped here).
    const double hectares = size.x() * size.y() / 1e4;
    CHECK(dead_ends >= std::floor(0.5 * hectares) - 1);  // one may find no place
    CHECK(dead_ends <= std::ceil(1.0 * hectares));
  }
  for (const char* kind : {"forest", "wall", "pocket", "dead_end", "overhang", "ceiling"}) {
    INFO(kind);
    CHECK(kinds[kind] >= 20);
  }
}

TEST_CASE("Map features keep their spacing", "[layout][map]") {
  const auto gen = Generator();
  for (uint64_t m = 0; m < 6; ++m) {
    const auto s = SampleLayout(*gen, 5 * m, kAccept);
    INFO(s->name());
    std::vector<const Obstacle*> parts;
    for (const Obstacle& o : s->obstacles()) {
      if (!Feature(o).empty()) parts.push_back(&o);
    }
    double closest = INFINITY;
    for (const Obstacle* a : parts) {
      const std::vector<Eigen::Vector2d> outline = Outline(*a, 0.05);
      for (const Obstacle* b : parts) {
        if (Feature(*a) == Feature(*b)) continue;
        for (const Eigen::Vector2d& q : outline) closest = std::min(closest, FootprintSdf(*b, q));
      }
    }
    // The footprints keep 3 m; the parts inside them at least as much (the outline's
    // samples are 5 cm apart).
    CHECK(closest >= 3 - 0.05);
  }
}

TEST_CASE("Missions across a map go every way and keep every constraint", "[layout][map]") {
  const auto gen = Generator();
  int quadrant[4] = {0, 0, 0, 0};
  int climbs = 0, descents = 0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const auto s = SampleLayout(*gen, static_cast<uint64_t>(i), kAccept);
    const Eigen::Vector3d d = s->goal() - s->start();
    CHECK(d.norm() >= 20 - 1e-9);
    CHECK(d.norm() <= 100 + 1e-9);
    quadrant[(d.x() >= 0 ? 0 : 1) + (d.y() >= 0 ? 0 : 2)]++;
    climbs += d.z() > 1;
    descents += d.z() < -1;
    if (i % 20 == 3) {
      INFO(s->name());
      test::LayoutLimits limits;
      limits.cutting_static = 1;
      limits.max_bounding_m = 1.8;
      test::CheckLayoutConstraints(*s, limits);
    }
  }
  for (int q : quadrant) CHECK(q >= n / 8);
  CHECK(climbs >= n / 5);
  CHECK(descents >= n / 5);
}

TEST_CASE("A map layout exports and loads back bit-identical", "[layout][map]") {
  const auto gen = Generator();
  const auto s = SampleLayout(*gen, 7, kAccept);
  const Scenario back = Scenario::FromYaml(ScenarioToYaml(*s), "export.yaml");
  REQUIRE(back.obstacles().size() == s->obstacles().size());
  for (size_t i = 0; i < back.obstacles().size(); ++i) {
    const Obstacle &a = s->obstacles()[i], &b = back.obstacles()[i];
    INFO(a.name);
    CHECK(a.name == b.name);
    CHECK(a.rotation == b.rotation);
    CHECK(a.shape.box_size_m == b.shape.box_size_m);
    CHECK(a.shape.radius_m == b.shape.radius_m);
    CHECK(Center(a) == Center(b));
  }
  CHECK(ScenarioToYaml(back) == ScenarioToYaml(*s));
}

TEST_CASE("The shipped maps suites draw train and test maps apart", "[layout][map]") {
  std::set<std::string> train_maps;
  for (const char* file : {"maps_train", "maps_test"}) {
    const std::string text =
        test::Edit(test::ReadSourceFile(std::string("configs/scenarios/") + file + ".yaml"),
                   "path_check: true", "path_check: false");
    const auto gen = std::make_shared<const Scenario>(Scenario::FromYaml(text, file));
    for (uint64_t m = 0; m < 8; ++m) {
      const std::string map = MapText(*SampleLayout(*gen, 10 * m, kAccept));
      CHECK(!map.empty());
      if (std::string(file) == "maps_train") {
        train_maps.insert(map);
      } else {
        CHECK(train_maps.count(map) == 0);
      }
    }
  }
  CHECK(train_maps.size() == 8);
}

TEST_CASE("Every bad map key is a keyed error", "[layout][map][errors]") {
  struct Case {
    std::string from, to, message;
  };
  const std::vector<Case> cases = {
      {"missions_per_map: 5", "missions_per_map: 0",
       "maps.yaml: layout.map.missions_per_map: must be >= 1, got 0"},
      {"spacing: 3", "spacing: -1", "maps.yaml: layout.map.spacing: must be >= 0, got -1"},
      {"spacing: 3", "spacing: 3\n    towers: {count: 1}",
       "maps.yaml: layout.map.towers: unknown key (allowed: ceilings, dead_ends, forests, "
       "missions_per_map, overhangs, pockets, spacing, walls)"},
      {"forests: {count: [1, 2],", "forests: {count: [1, 2], per_ha: 1,",
       "maps.yaml: layout.map.forests.count: give count or per_ha, not both"},
      {"walls: {count: 1,", "walls: {",
       "maps.yaml: layout.map.walls.count: missing (or give per_ha, a density)"},
      {"dead_ends: {per_ha: [0.5, 1.0]", "dead_ends: {per_ha: [0.5, 1e6]",
       "maps.yaml: layout.map.dead_ends.per_ha: must be <= 1000, got 1320000"},
      {"gap_width: [6, 8]}", "gap_width: [6, 9]}",
       "maps.yaml: layout.map.walls.gap_width: the widest openings (3 x 9 m) do not fit in the "
       "shortest wall (25 m)"},
      {"gaps: [1, 3],", "gaps: 0,", "maps.yaml: layout.map.walls.gap_width: given, but gaps is 0"},
      {"pillars: [5, 9]", "pillars: [0, 9]",
       "maps.yaml: layout.map.forests.pillars: must be >= 1, got 0"},
      {"pillar_radius: [0.5, 1.5]", "pillar_radius: [-0.5, 1.5]",
       "maps.yaml: layout.map.forests.pillar_radius: must be > 0, got -0.5"},
      {"width: [8, 12], depth", "width: [12, 8], depth",
       "maps.yaml: layout.map.pockets.width: empty range: min > max, got [12, 8]"},
      {"clearance: [5, 9]", "clearance: [5, 25]",
       "maps.yaml: layout.map.ceilings.clearance: must stay below the smallest area's top (25 m "
       "above the floor), reaches 25.5"},
      {"altitude: [5, 10]}", "altitude: [5, 24]}",
       "maps.yaml: layout.map.overhangs.altitude: must stay below the smallest area's top (25 m "
       "above the floor), reaches 26"},
      {"reach: [8, 12],", "reach: [8, 12], width: 3,",
       "maps.yaml: layout.map.overhangs.width: unknown key (allowed: altitude, count, length, "
       "per_ha, reach, thickness)"},
      {"  mission: {distance: [20, 100], altitude: [2, 20], margin: 5}\n", "",
       "maps.yaml: layout.map: draws its missions anywhere in the map: give layout.mission too"},
  };
  for (const Case& c : cases) {
    INFO(c.to);
    CHECK_THROWS_WITH(Scenario::FromYaml(test::Edit(kMaps, c.from, c.to), "maps.yaml"), c.message);
  }
  const std::string empty =
      "name: m\nbounds: {min: [0, 0, 0], max: [50, 50, 20]}\nstart: [5, 5, 5]\ngoal: [40, 40, 5]\n"
      "layout:\n  mission: {distance: [20, 30], altitude: [2, 10], margin: 5}\n"
      "  map: {missions_per_map: 2}\n";
  CHECK_THROWS_WITH(Scenario::FromYaml(empty, "maps.yaml"),
                    "maps.yaml: layout.map: lists no feature (give forests, walls, pockets, "
                    "dead_ends, overhangs or ceilings)");
}

}  // namespace
}  // namespace uavnav::geometry
