// AabbTree's visits against testing every box (the truth: each box's own predicate), the tree's
// shape (every box in one leaf, nodes holding their boxes), and its errors; RandomMapYaml's
// maps: determinism, counts, the free mission ends, and its errors.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "test_support.h"
#include "uavnav/geometry/aabb_tree.h"
#include "uavnav/geometry/random_map.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {
namespace {

// Signed distance to a box, written independently: sampled along each axis by hand.
double BoxSdf(const Aabb& b, const Eigen::Vector3d& p) {
  double outside = 0.0, inside = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double below = b.lo[a] - p[a], above = p[a] - b.hi[a];
    const double excess = std::max(below, above);
    if (excess > 0) outside += excess * excess;
    inside = std::max(inside, excess);
  }
  return outside > 0 ? std::sqrt(outside) : inside;
}

std::vector<Aabb> RandomBoxes(test::Rng& rng, int n, double side) {
  std::vector<Aabb> boxes(n);
  for (Aabb& b : boxes) {
    const Eigen::Vector3d c(rng.Uniform(0, side), rng.Uniform(0, side), rng.Uniform(0, 50));
    const Eigen::Vector3d h(rng.Uniform(0, 8), rng.Uniform(0, 8), rng.Uniform(0, 20));
    b.lo = c - h;
    b.hi = c + h;
  }
  return boxes;
}

std::set<int> Visited(const AabbTree& tree, const std::function<bool(const AabbTree&,
                                                                        std::vector<int>*)>& run) {
  std::vector<int> ids;
  run(tree, &ids);
  const std::set<int> unique(ids.begin(), ids.end());
  CHECK(unique.size() == ids.size());  // each at most once
  return unique;
}

TEST_CASE("AabbTree visits exactly the boxes each query's predicate keeps", "[aabb_tree]") {
  test::Rng rng(3301);
  for (const int n : {1, 3, 4, 5, 17, 1000, 4000}) {
    INFO("n = " << n);
    const std::vector<Aabb> boxes = RandomBoxes(rng, n, 600.0);
    std::vector<int> ids(n);
    for (int k = 0; k < n; ++k) ids[k] = 10 * k + 7;  // ids are not positions
    const AabbTree tree(boxes, ids);
    REQUIRE(tree.size() == n);
    for (int trial = 0; trial < 60; ++trial) {
      const Eigen::Vector3d p(rng.Uniform(-50, 650), rng.Uniform(-50, 650), rng.Uniform(-10, 60));
      const Eigen::Vector3d q = p + Eigen::Vector3d(rng.Uniform(-40, 40), rng.Uniform(-40, 40),
                                                    rng.Uniform(-10, 10));
      const double range = rng.Uniform(-3, 40);
      const Eigen::Vector3d direction =
          Eigen::Vector3d(rng.Uniform(-1, 1), rng.Uniform(-1, 1), rng.Uniform(-1, 1)).normalized();
      std::set<int> near, segment, sampled_hits;
      std::map<int, int> where;
      for (int k = 0; k < n; ++k) {
        if (BoxSdf(boxes[k], p) <= range) near.insert(ids[k]);
        // The truth for the segment: the gap between the box and the segment's box.
        Eigen::Vector3d gap;
        for (int a = 0; a < 3; ++a) {
          gap[a] = std::max({0.0, boxes[k].lo[a] - std::max(p[a], q[a]),
                             std::min(p[a], q[a]) - boxes[k].hi[a]});
        }
        if (gap.norm() <= range) segment.insert(ids[k]);
        // The ray, sampled every 1 cm: a sample inside the box is a hit the tree must visit.
        const double reach = std::max(range, 0.0);
        for (double t = 0; BoxSdf(boxes[k], p) <= reach && t <= reach; t += 0.01) {
          if (BoxSdf(boxes[k], p + t * direction) <= 0) {
            sampled_hits.insert(ids[k]);
            break;
          }
        }
        where[ids[k]] = k;
      }
      CHECK(Visited(tree, [&](const AabbTree& t, std::vector<int>* out) {
              return t.VisitNear(p, range, [out](int id) {
                out->push_back(id);
                return true;
              });
            }) == near);
      CHECK(Visited(tree, [&](const AabbTree& t, std::vector<int>* out) {
              return t.VisitNearSegment(p, q, range, [out](int id) {
                out->push_back(id);
                return true;
              });
            }) == segment);
      const std::set<int> ray = Visited(tree, [&](const AabbTree& t, std::vector<int>* out) {
        return t.VisitAlongRay(p, direction.cwiseInverse(), std::max(range, 0.0), [out](int id) {
          out->push_back(id);
          return true;
        });
      });
      CHECK(std::includes(ray.begin(), ray.end(), sampled_hits.begin(), sampled_hits.end()));
      for (int id : ray) {
        // A visited box is met within the range: where the entry says, the ray is on it.
        const Aabb& b = boxes[where[id]];
        const double t = RayEntersBox(b.lo, b.hi, p, direction.cwiseInverse());
        CHECK(t <= std::max(range, 0.0));
        CHECK(BoxSdf(b, p + t * direction) <= 1e-9);
      }
    }
  }
}

TEST_CASE("A ray's entry into a box: inside, axis-parallel, touching, behind", "[aabb_tree]") {
  const Eigen::Vector3d lo(0, 0, 0), hi(2, 2, 2);
  const auto inverse = [](const Eigen::Vector3d& d) { return Eigen::Vector3d(d.cwiseInverse()); };
  CHECK(RayEntersBox(lo, hi, Eigen::Vector3d(1, 1, 1), inverse({1, 0, 0})) == 0.0);
  CHECK(RayEntersBox(lo, hi, Eigen::Vector3d(-3, 1, 1), inverse({1, 0, 0})) == 3.0);
  CHECK(RayEntersBox(lo, hi, Eigen::Vector3d(-3, 2, 1), inverse({1, 0, 0})) == 3.0);  // a face
  CHECK(std::isinf(RayEntersBox(lo, hi, Eigen::Vector3d(-3, 2.5, 1), inverse({1, 0, 0}))));
  CHECK(std::isinf(RayEntersBox(lo, hi, Eigen::Vector3d(5, 1, 1), inverse({1, 0, 0}))));
  CHECK(SignedDistanceToBox(lo, hi, Eigen::Vector3d(1, 1, 0.5)) == -0.5);
  CHECK(SignedDistanceToBox(lo, hi, Eigen::Vector3d(5, 6, 1)) == 5.0);
  CHECK(SegmentToBoxLowerBound(Eigen::Vector3d(4, -1, 1), Eigen::Vector3d(4, 3, 1), lo, hi) == 2.0);
}

TEST_CASE("AabbTree keeps every box in one leaf under nodes that hold it", "[aabb_tree]") {
  test::Rng rng(3302);
  const std::vector<Aabb> boxes = RandomBoxes(rng, 777, 300.0);
  std::vector<int> ids(boxes.size());
  for (size_t k = 0; k < ids.size(); ++k) ids[k] = static_cast<int>(k);
  const AabbTree tree(boxes, ids);
  std::vector<int> seen(boxes.size(), 0);
  // Depth first from the root, each node's box holding its children's.
  std::vector<std::pair<int, int>> stack{{0, 0}};
  int depth_max = 0;
  while (!stack.empty()) {
    const auto [index, depth] = stack.back();
    stack.pop_back();
    depth_max = std::max(depth_max, depth);
    const AabbTree::Node& node = tree.nodes()[index];
    if (node.count == 0) {
      for (int c : {node.begin, node.begin + 1}) {
        const AabbTree::Node& child = tree.nodes()[c];
        CHECK((child.lo.array() >= node.lo.array()).all());
        CHECK((child.hi.array() <= node.hi.array()).all());
        stack.push_back({c, depth + 1});
      }
      continue;
    }
    CHECK(node.count <= AabbTree::kLeafSize);
    for (int k = node.begin; k < node.begin + node.count; ++k) {
      const int id = tree.items()[k];
      ++seen[id];
      CHECK(tree.item_box(k).lo == boxes[id].lo);
      CHECK((boxes[id].lo.array() >= node.lo.array()).all());
      CHECK((boxes[id].hi.array() <= node.hi.array()).all());
    }
  }
  CHECK(std::all_of(seen.begin(), seen.end(), [](int s) { return s == 1; }));
  CHECK(depth_max <= 9);  // ⌈log2(777 / 4)⌉ + 1 = 9
}

TEST_CASE("AabbTree stops when the visitor says so, and an empty one visits nothing",
          "[aabb_tree]") {
  test::Rng rng(3303);
  const std::vector<Aabb> boxes = RandomBoxes(rng, 100, 10.0);
  std::vector<int> ids(100, 1);
  const AabbTree tree(boxes, ids);
  int calls = 0;
  CHECK_FALSE(tree.VisitNear(Eigen::Vector3d(5, 5, 5), 1e9, [&](int) { return ++calls < 3; }));
  CHECK(calls == 3);
  const AabbTree empty;
  CHECK(empty.empty());
  CHECK(empty.VisitNear(Eigen::Vector3d::Zero(), 1e9, [](int) { return false; }));
}

TEST_CASE("AabbTree refuses mismatched sizes and bad boxes", "[aabb_tree]") {
  Aabb flipped;
  flipped.lo = Eigen::Vector3d(1, 0, 0);
  REQUIRE_THROWS_WITH(AabbTree({Aabb{}}, {}), "AabbTree: 1 boxes for 0 ids");
  REQUIRE_THROWS_WITH(AabbTree({Aabb{}, flipped}, {0, 1}),
                      "AabbTree: box 1 must be finite with lo <= hi");
  Aabb nan;
  nan.hi.x() = std::nan("");
  REQUIRE_THROWS_WITH(AabbTree({nan}, {0}), "AabbTree: box 0 must be finite with lo <= hi");
}

TEST_CASE("Random maps: the same seed, the same map; counts, area and free mission ends",
          "[random_map]") {
  RandomMapSpec spec;
  spec.num_static = 600;
  spec.num_moving = 60;
  spec.seed = 7;
  CHECK(RandomMapYaml(spec) == RandomMapYaml(spec));
  RandomMapSpec other = spec;
  other.seed = 8;
  CHECK(RandomMapYaml(spec) != RandomMapYaml(other));
  const auto scenario = RandomMapScenario(spec);
  CHECK(scenario->num_static() == 600);
  CHECK(scenario->num_dynamic() == 60);
  const double side = 500 + 900 * std::sqrt(600 / 5000.0);
  CHECK(scenario->bounds_max().x() == Approx(side).margin(1e-4));
  CHECK((scenario->goal() - scenario->start()).head<2>().norm() == Approx(250).margin(1e-3));
  // Every obstacle clears both ends by 6 m wherever its trajectory takes it (sampled).
  World world(scenario, 0.0);
  for (const Eigen::Vector3d& end : {scenario->start(), scenario->goal()}) {
    for (int i : world.active()) {
      const Trajectory& path = world.trajectory(i);
      const int samples = path.is_dynamic() ? 200 : 1;
      for (int s = 0; s < samples; ++s) {
        const double t = path.period_s() * s / samples;
        REQUIRE(world.ClearanceToAt(i, end, t).distance_m >= 6.0 - 1e-9);
      }
    }
  }
  // Each motion kind appears.
  std::set<TrajectoryType> kinds;
  for (const Obstacle& o : scenario->obstacles()) kinds.insert(o.trajectory.params().type);
  CHECK(kinds.size() == 7);
}

TEST_CASE("Random map specs out of range are refused by name", "[random_map]") {
  RandomMapSpec spec;
  spec.num_static = -1;
  REQUIRE_THROWS_WITH(RandomMapYaml(spec), "RandomMapSpec: num_static: must be >= 0, got -1");
  spec = RandomMapSpec{};
  spec.height_m = 10;
  REQUIRE_THROWS_WITH(RandomMapYaml(spec), "RandomMapSpec: height_m: must be >= 40, got 10");
  spec = RandomMapSpec{};
  spec.mission_m = 1000;
  REQUIRE_THROWS_WITH(RandomMapYaml(spec),
                      "RandomMapSpec: mission_m: must be > 0 and < 0.9 of the side, got 1000");
}

}  // namespace
}  // namespace uavnav::geometry
