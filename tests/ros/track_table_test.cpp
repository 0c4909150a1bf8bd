// The navigation node's map of tracked obstacles: which obstacle index (shape) a marker takes,
// when the map grows or is compacted, and the tracks' extrapolation — each against a closed
// form.
#include "uavnav/ros/track_table.h"

#include <catch2/catch.hpp>
#include <memory>
#include <string>
#include <vector>

namespace uavnav::ros {
namespace {

// One static box and two moving obstacles (a sphere "ball" r = 1.5 and a cylinder "drum").
std::shared_ptr<const geometry::Scenario> Base() {
  return std::make_shared<const geometry::Scenario>(geometry::Scenario::FromYaml(
      "name: base\nbounds: {min: [0, 0, 0], max: [60, 60, 30]}\nstart: [5, 5, 5]\ngoal: [55, 55, "
      "5]\n"
      "static_obstacles:\n  - {name: wall, shape: box, size: [2, 10, 20], position: [30, 30, 10]}\n"
      "dynamic_obstacles:\n"
      "  - {name: ball, shape: sphere, radius: 1.5, trajectory: {type: circular, center: [20, 40, "
      "5],"
      " radius: 3, angular_speed: 0.2}}\n"
      "  - {name: drum, shape: cylinder, radius: 1, height: 2, trajectory: {type: vertical,"
      " center: [40, 20, 5], amplitude: 2, angular_speed: 0.3}}\n",
      "base"));
}

ObstacleMarker Sphere(const std::string& ns, int id, double radius, const Eigen::Vector3d& center,
                      const std::string& name = "") {
  ObstacleMarker m;
  m.stamp_s = 10.0;
  m.frame_id = "map";
  m.ns = ns;
  m.id = id;
  m.type = kMarkerSphere;
  m.scale = Eigen::Vector3d::Constant(2 * radius);
  m.position = center;
  m.has_velocity = true;
  m.velocity = {1.0, -0.5, 0.25};
  m.name = name;
  return m;
}

ObstacleSnapshot Snapshot(std::vector<ObstacleMarker> markers) {
  ObstacleSnapshot s;
  s.markers = std::move(markers);
  s.receipt_s = 10.0;
  return s;
}

TEST_CASE("tracks: a marker naming a moving obstacle of the map with its shape takes its index") {
  TrackTable table(Base(), 0.3);
  REQUIRE(table.base().obstacles()[1].name == "ball");  // static first (wall 0), then moving
  CHECK(table.Update(Snapshot({Sphere("sim", 7, 1.5, {10, 10, 5}, "ball")})) == MapChange::kNone);
  REQUIRE(table.tracks().size() == 1);
  CHECK(table.tracks()[0].obstacle == 1);
  CHECK(table.num_extra_slots() == 0);
  // The same name with another shape is not that obstacle: a new slot of its own shape.
  CHECK(table.Update(Snapshot({Sphere("sim", 7, 1.6, {10, 10, 5}, "ball")})) == MapChange::kGrown);
  CHECK(table.tracks()[0].obstacle == 3);
  CHECK(table.map().scenario().obstacles()[3].shape.radius_m == 1.6);
}

TEST_CASE("tracks: unnamed shapes are rounded up to 1 cm and keep their slot") {
  TrackTable table(Base(), 0.3);
  CHECK(table.Update(Snapshot({Sphere("t", 1, 1.234, {10, 10, 5}),
                               Sphere("t", 2, 1.234, {20, 10, 5})})) == MapChange::kGrown);
  CHECK(table.num_extra_slots() == 2);
  const auto& obstacles = table.map().scenario().obstacles();
  REQUIRE(obstacles.size() == 5);
  CHECK(obstacles[3].shape.radius_m == Approx(1.24).epsilon(1e-12));
  CHECK(obstacles[3].dynamic);
  // Clearance to a slot at a track's centre: the closed form |p - c| - r - r_uav.
  const Eigen::Vector3d p(10, 14, 5);
  CHECK(table.map().ClearanceToAtCenter(3, p, {10, 10, 5}).distance_m ==
        Approx(4.0 - 1.24 - 0.3).epsilon(1e-12));
  // Next snapshot: same tracks, swapped order: each keeps its slot; no growth.
  CHECK(table.Update(Snapshot({Sphere("t", 2, 1.234, {20, 11, 5}),
                               Sphere("t", 1, 1.234, {10, 11, 5})})) == MapChange::kNone);
  REQUIRE(table.tracks().size() == 2);
  CHECK(table.tracks()[0].key == "t#1");
  CHECK(table.tracks()[0].obstacle == 3);
  CHECK(table.tracks()[1].key == "t#2");
  CHECK(table.tracks()[1].obstacle == 4);
  // Track 1 is gone; a new track of the same (rounded) shape takes its free slot.
  CHECK(table.Update(Snapshot({Sphere("t", 2, 1.234, {20, 12, 5}),
                               Sphere("t", 9, 1.2351, {0, 0, 5})})) == MapChange::kNone);
  CHECK(table.tracks()[0].key == "t#9");
  CHECK(table.tracks()[0].obstacle == 3);
  // A shape that does not fit any free slot grows the map; the others keep their indices.
  CHECK(table.Update(Snapshot({Sphere("t", 2, 1.234, {20, 12, 5}),
                               Sphere("t", 9, 1.25, {0, 0, 5})})) == MapChange::kGrown);
  CHECK(table.tracks()[0].obstacle == 4);
  CHECK(table.tracks()[1].obstacle == 5);
  CHECK(table.map().scenario().obstacles()[5].shape.radius_m == Approx(1.25));
}

TEST_CASE("tracks: beyond max_slots the map keeps only the current tracks' shapes") {
  TrackTable table(Base(), 0.3, 2);
  table.Update(Snapshot({Sphere("t", 1, 1.0, {10, 10, 5}), Sphere("t", 2, 1.1, {20, 10, 5})}));
  CHECK(table.num_extra_slots() == 2);
  CHECK(table.Update(Snapshot({Sphere("t", 3, 1.2, {10, 10, 5})})) == MapChange::kCompacted);
  CHECK(table.num_extra_slots() == 1);
  CHECK(table.tracks()[0].obstacle == 3);
  CHECK(table.map().scenario().obstacles().size() == 4);
  CHECK(table.map().scenario().obstacles()[3].shape.radius_m == Approx(1.2));
}

TEST_CASE("tracks: moved on at their velocity to the time asked, in index order") {
  TrackTable table(Base(), 0.3);
  ObstacleMarker drum;
  drum.stamp_s = 9.5;
  drum.frame_id = "map";
  drum.ns = "sim";
  drum.id = 2;
  drum.type = kMarkerCylinder;
  drum.scale = {2, 2, 2};
  drum.position = {40, 20, 5};
  drum.name = "drum";  // no velocity: a standing obstacle
  table.Update(Snapshot({Sphere("sim", 1, 1.5, {10, 10, 5}, "ball"), drum}));
  std::vector<geometry::TrackedObstacle> tracks;
  table.TracksAt(10.4, &tracks);
  REQUIRE(tracks.size() == 2);
  CHECK(tracks[0].obstacle == 1);
  CHECK(tracks[0].center.isApprox(Eigen::Vector3d(10.4, 9.8, 5.1), 1e-12));
  CHECK(tracks[0].age_s == Approx(0.4));
  CHECK(tracks[1].obstacle == 2);
  CHECK(tracks[1].center == Eigen::Vector3d(40, 20, 5));
  CHECK(tracks[1].velocity == Eigen::Vector3d::Zero());
  CHECK(tracks[1].age_s == Approx(0.9));
  CHECK(table.stamp_s() == 10.0);  // the newest marker
}

TEST_CASE("tracks: a rotated box keeps its orientation in its slot") {
  TrackTable table(Base(), 0.0);
  ObstacleMarker box;
  box.stamp_s = 1;
  box.frame_id = "map";
  box.type = kMarkerCube;
  box.scale = {4, 2, 2};
  box.position = {10, 10, 5};
  // Yaw 90 degrees: the long edge along y.
  box.orientation = Eigen::Quaterniond(std::cos(M_PI / 4), 0, 0, std::sin(M_PI / 4));
  table.Update(Snapshot({box}));
  const int slot = table.tracks()[0].obstacle;
  // 1 m beyond the long edge's end along y, and along x beyond the short half-width.
  CHECK(table.map().ClearanceToAtCenter(slot, {10, 13, 5}, {10, 10, 5}).distance_m ==
        Approx(1.0).epsilon(1e-9));
  CHECK(table.map().ClearanceToAtCenter(slot, {12, 10, 5}, {10, 10, 5}).distance_m ==
        Approx(1.0).epsilon(1e-9));
}

}  // namespace
}  // namespace uavnav::ros
