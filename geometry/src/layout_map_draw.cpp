// Whole-area maps of the layout generator (internal::DrawMap; layout_map.h states the algorithm).
#include "layout_map_draw.h"

#include <cmath>

#include "layout_moving.h"
#include "layout_rng.h"
#include "uavnav/core/yaml_reader.h"

namespace uavnav::geometry {

uint64_t MapIndex(const LayoutSpec& spec, uint64_t layout_index) {
  return spec.map ? layout_index / static_cast<uint64_t>(spec.map->missions_per_map) : layout_index;
}

namespace internal {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;
// Map streams take salts with the top bit set: a file's `seed` is below 2^31, so no mission
// stream (salt = seed) is ever a map stream.
constexpr uint64_t kMapStreamBit = 1ull << 63;

// A feature's footprint on the floor: a rectangle that holds it (centre, half extents along
// its local x and y, turned by yaw).
struct Footprint {
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_m = Eigen::Vector2d::Zero();
  double yaw_deg = 0.0;

  Eigen::Vector2d Axis(int i) const {
    const double yaw = core::kDegToRad * yaw_deg;
    return i == 0 ? Eigen::Vector2d(std::cos(yaw), std::sin(yaw))
                  : Eigen::Vector2d(-std::sin(yaw), std::cos(yaw));
  }
};

// True when the two rectangles, each grown by `margin` on every side, overlap (separating
// axis test over the four edge normals). Non-overlapping grown rectangles are at least
// 2 * margin apart (a grown rectangle holds the rounded Minkowski sum).
bool Overlap(const Footprint& a, const Footprint& b, double margin) {
  const Eigen::Vector2d d = b.center - a.center;
  for (const Footprint* f : {&a, &b}) {
    for (int i = 0; i < 2; ++i) {
      const Eigen::Vector2d n = f->Axis(i);
      double reach = 0.0;
      for (const Footprint* g : {&a, &b}) {
        reach += (g->half_m.x() + margin) * std::abs(g->Axis(0).dot(n)) +
                 (g->half_m.y() + margin) * std::abs(g->Axis(1).dot(n));
      }
      if (std::abs(d.dot(n)) > reach) return false;
    }
  }
  return true;
}

// Draws the features of a map one after another, keeping their footprints apart.
class MapDrawer {
 public:
  MapDrawer(const LayoutSpec& spec, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
            uint64_t map_index, std::set<std::string>* names)
      : spec_(spec),
        map_(*spec.map),
        rng_(spec.seed | kMapStreamBit, map_index),
        lo_(lo),
        hi_(hi),
        names_(names) {}

  DrawnMap Draw() {
    if (spec_.area) hi_ = lo_ + rng_.Box(spec_.area->size_m);
    floor_ha_ = (hi_.x() - lo_.x()) * (hi_.y() - lo_.y()) / 1e4;
    if (map_.forests) Place(map_.forests->count, [&](int i) { return Forest(i); });
    if (map_.walls) Place(map_.walls->count, [&](int i) { return Wall(i); });
    if (map_.pockets)
      Place(map_.pockets->count, [&](int i) { return Pocket(*map_.pockets, "pocket", i); });
    if (map_.dead_ends)
      Place(map_.dead_ends->count, [&](int i) { return Pocket(*map_.dead_ends, "dead_end", i); });
    if (map_.overhangs) Place(map_.overhangs->count, [&](int i) { return Overhang(i); });
    if (map_.ceilings) Place(map_.ceilings->count, [&](int i) { return Ceiling(i); });
    return {hi_, std::move(obstacles_)};
  }

 private:
  // A drawn feature before it is placed: its parts and footprint.
  struct Feature {
    std::vector<Obstacle> parts;
    Footprint footprint;
  };

  // Draws count features with `draw`, each redrawn until its footprint keeps the spacing.
  template <typename DrawFeature>
  void Place(const FeatureCount& c, DrawFeature draw) {
    const int count = c.per_ha ? rng_.RoundStochastically(rng_.Uniform(*c.per_ha) * floor_ha_)
                               : rng_.Int(c.count);
    for (int i = 0; i < count; ++i) {
      for (int attempt = 0; attempt < spec_.max_attempts; ++attempt) {
        Feature f = draw(i);
        if (!Fits(f.footprint)) continue;
        footprints_.push_back(f.footprint);
        for (Obstacle& o : f.parts) {
          o.name = UniqueName(o.name, names_);
          obstacles_.push_back(std::move(o));
        }
        break;
      }
    }
  }

  bool Fits(const Footprint& f) const {
    for (const Footprint& e : footprints_) {
      if (Overlap(f, e, 0.5 * map_.spacing_m)) return false;
    }
    return true;
  }

  // A uniform point of the floor and a uniform heading.
  Eigen::Vector2d DrawCenter() {
    return {rng_.Uniform(lo_.x(), hi_.x()), rng_.Uniform(lo_.y(), hi_.y())};
  }

  // A box of full size `size` whose local (x, y) axes are turned by yaw_deg, centred at
  // (centre + R(yaw)·local_xy, floor + bottom + size.z / 2). The rotation is made from the
  // degrees as the scenario parser makes it, so that an exported map loads back bit-identical.
  Obstacle Box(const std::string& name, const Eigen::Vector2d& center, double yaw_deg,
               const Eigen::Vector2d& local_xy, double bottom, const Eigen::Vector3d& size) const {
    Obstacle o;
    o.name = name;
    o.shape.type = ShapeType::kBox;
    o.shape.box_size_m = size;
    o.rpy_deg = Eigen::Vector3d(0, 0, yaw_deg);
    const Eigen::Vector3d rpy = core::kDegToRad * o.rpy_deg;
    o.rotation = RotationFromRpy(rpy[0], rpy[1], rpy[2]);
    const double c = std::cos(rpy[2]), s = std::sin(rpy[2]);
    TrajectoryParams q;
    q.center_m = Eigen::Vector3d(center.x() + c * local_xy.x() - s * local_xy.y(),
                                 center.y() + s * local_xy.x() + c * local_xy.y(),
                                 lo_.z() + bottom + 0.5 * size.z());
    o.trajectory = Trajectory(q);
    return o;
  }

  Feature Forest(int i) {
    const ForestSpec& k = *map_.forests;
    Feature f;
    f.footprint.center = DrawCenter();
    const double radius = rng_.Uniform(k.radius_m);
    f.footprint.half_m.setConstant(radius + k.pillar_radius_m.max);
    const int pillars = rng_.Int(k.pillars);
    std::vector<Eigen::Vector3d> axes;  // x, y, radius
    for (int j = 0; j < pillars; ++j) {
      for (int attempt = 0; attempt < spec_.max_attempts; ++attempt) {
        const double r = radius * std::sqrt(rng_.Unit()), angle = rng_.Uniform(0.0, kTwoPi);
        const Eigen::Vector3d axis(f.footprint.center.x() + r * std::cos(angle),
                                   f.footprint.center.y() + r * std::sin(angle),
                                   rng_.Uniform(k.pillar_radius_m));
        const double height = rng_.Uniform(k.height_m);
        bool apart = true;
        for (const Eigen::Vector3d& b : axes) {
          apart = apart && (axis.head<2>() - b.head<2>()).norm() - axis.z() - b.z() >= k.gap_m;
        }
        if (!apart) continue;
        axes.push_back(axis);
        Obstacle o;
        o.name = "forest" + std::to_string(i) + "_p" + std::to_string(j);
        o.shape.type = ShapeType::kCylinder;
        o.shape.radius_m = axis.z();
        o.shape.height_m = height;
        TrajectoryParams q;
        q.center_m = Eigen::Vector3d(axis.x(), axis.y(), lo_.z() + 0.5 * height);
        o.trajectory = Trajectory(q);
        f.parts.push_back(std::move(o));
        break;
      }
    }
    return f;
  }

  Feature Wall(int i) {
    const WallSpec& k = *map_.walls;
    Feature f;
    const Eigen::Vector2d center = DrawCenter();
    const double yaw = rng_.Uniform(0.0, 360.0);
    const double length = rng_.Uniform(k.length_m), thickness = rng_.Uniform(k.thickness_m);
    const double height = rng_.Uniform(k.height_m);
    const int gaps = rng_.Int(k.gaps);
    std::vector<double> widths(gaps), weights(gaps + 1);
    double open = 0.0, total = 0.0;
    for (double& w : widths) open += (w = rng_.Uniform(k.gap_width_m));
    for (double& w : weights) total += (w = rng_.Uniform(0.5, 1.5));
    // Solid pieces share what the openings leave, by their weights, in order along the wall.
    double along = -0.5 * length;
    for (int p = 0; p <= gaps; ++p) {
      const double piece = (length - open) * weights[p] / total;
      f.parts.push_back(Box("wall" + std::to_string(i) + "_" + std::to_string(p), center, yaw,
                            {along + 0.5 * piece, 0.0}, 0.0, {piece, thickness, height}));
      along += piece + (p < gaps ? widths[p] : 0.0);
    }
    f.footprint = {center, {0.5 * length, 0.5 * thickness}, yaw};
    return f;
  }

  Feature Pocket(const PocketSpec& k, const std::string& kind, int i) {
    Feature f;
    const Eigen::Vector2d center = DrawCenter();
    const double yaw = rng_.Uniform(0.0, 360.0);
    const double width = rng_.Uniform(k.width_m), depth = rng_.Uniform(k.depth_m);
    const double t = rng_.Uniform(k.thickness_m), height = rng_.Uniform(k.height_m);
    const std::string base = kind + std::to_string(i) + "_";
    // Open towards the local +x: the inside is x in [-depth/2, depth/2], y in ±width/2.
    f.parts.push_back(Box(base + "back", center, yaw, {-0.5 * depth - 0.5 * t, 0.0}, 0.0,
                          {t, width + 2 * t, height}));
    for (double side : {1.0, -1.0}) {
      f.parts.push_back(Box(base + (side > 0 ? "left" : "right"), center, yaw,
                            {0.0, side * (0.5 * width + 0.5 * t)}, 0.0, {depth, t, height}));
    }
    f.footprint = {center, {0.5 * depth + t, 0.5 * width + t}, yaw};
    return f;
  }

  Feature Overhang(int i) {
    const OverhangSpec& k = *map_.overhangs;
    Feature f;
    const Eigen::Vector2d center = DrawCenter();
    const double yaw = rng_.Uniform(0.0, 360.0);
    const double length = rng_.Uniform(k.length_m), reach = rng_.Uniform(k.reach_m);
    const double t = rng_.Uniform(k.thickness_m), altitude = rng_.Uniform(k.altitude_m);
    const std::string base = "overhang" + std::to_string(i) + "_";
    // The slab spans x in ±reach/2; its support wall stands under its -x edge.
    f.parts.push_back(Box(base + "slab", center, yaw, {0.0, 0.0}, altitude, {reach, length, t}));
    f.parts.push_back(
        Box(base + "wall", center, yaw, {-0.5 * reach + 0.5 * t, 0.0}, 0.0, {t, length, altitude}));
    f.footprint = {center, {0.5 * reach, 0.5 * length}, yaw};
    return f;
  }

  Feature Ceiling(int i) {
    const CeilingSpec& k = *map_.ceilings;
    Feature f;
    const Eigen::Vector2d center = DrawCenter();
    const double yaw = rng_.Uniform(0.0, 360.0);
    const double length = rng_.Uniform(k.length_m), width = rng_.Uniform(k.width_m);
    const double clearance = rng_.Uniform(k.clearance_m);
    const double height = hi_.z() - lo_.z() - clearance;
    f.parts.push_back(Box("ceiling" + std::to_string(i), center, yaw, {0.0, 0.0}, clearance,
                          {length, width, height}));
    f.footprint = {center, {0.5 * length, 0.5 * width}, yaw};
    return f;
  }

  const LayoutSpec& spec_;
  const MapSpec& map_;
  LayoutRng rng_;
  Eigen::Vector3d lo_, hi_;
  std::set<std::string>* names_;
  double floor_ha_ = 0.0;
  std::vector<Footprint> footprints_;
  std::vector<Obstacle> obstacles_;
};

}  // namespace

DrawnMap DrawMap(const LayoutSpec& spec, const Eigen::Vector3d& bounds_min,
                 const Eigen::Vector3d& bounds_max, uint64_t map_index,
                 std::set<std::string>* names) {
  return MapDrawer(spec, bounds_min, bounds_max, map_index, names).Draw();
}

}  // namespace internal
}  // namespace uavnav::geometry
