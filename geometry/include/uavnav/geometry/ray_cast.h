#pragma once
/**
 * @file
 * Analytic ray casting against the obstacle shapes and the inside of the flight volume:
 * the range sensor of the `rays` observation (hybrid::UavNavEnv).
 *
 * A ray is origin + t·direction, t ≥ 0, with a unit direction. Every cast returns the distance
 * t to the first surface point hit, clipped to max_range (max_range when nothing is hit within
 * it). Conventions, the same for every function here:
 *  - an origin inside a shape or on its surface reads 0 (the sensor is "blinded", which is the
 *    honest reading of a UAV centre inside an obstacle);
 *  - a grazing ray that touches a surface in one point (a tangent, an edge, a face it runs
 *    along) counts as a hit, at the touching point;
 *  - distances are from the origin to the obstacle surface; the UAV radius is not subtracted.
 * Closed forms: sphere, a quadratic; box, the slab method in the box's local frame (its fixed
 * rotation); cylinder, the lateral quadratic in the local frame plus the two end caps; a mesh
 * chunk, Möller–Trumbore against each triangle (RayHitMesh: a surface, no inside); a box set,
 * the slab method per box (RayHitBoxSet).
 */

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "uavnav/geometry/aabb_tree.h"
#include "uavnav/geometry/scenario.h"
#include "uavnav/geometry/box_set.h"
#include "uavnav/geometry/triangle_mesh.h"
#include "uavnav/geometry/world.h"

namespace uavnav::geometry {

/** Which of a World's active obstacles a ray sees. */
enum class RayTargets {
  /** Static obstacles only (Scenario entries of static_obstacles). */
  kStatic,
  /** Every active obstacle at the world's current time. */
  kAll,
};

/**
 * Distance along the ray to the surface of `obstacle` centred at `center` (its rotation kept).
 * @param obstacle the shape and its rotation (its trajectory is not used).
 * @param center where the shape's centre is, world frame, metres.
 * @param origin the ray's start, world frame, metres.
 * @param direction unit vector, world frame.
 * @param max_range_m > 0 (may be +inf), metres.
 * @return t ∈ [0, max_range_m]: 0 when the origin is inside or on the surface, max_range_m on a
 * miss (+inf for an infinite range).
 * @throws std::invalid_argument when origin or direction is not finite, |direction| differs
 * from 1 by more than 1e-6, or max_range_m is not > 0.
 */
double RayCastObstacle(const Obstacle& obstacle, const Eigen::Vector3d& center,
                       const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                       double max_range_m);

/**
 * Distance along the ray from an origin inside the axis-aligned box [lo, hi] to its walls
 * (the flight volume seen from inside: bounds and the altitude floor).
 * @return t ∈ [0, max_range_m]; 0 when the origin is outside or on a wall it heads out of.
 * @throws std::invalid_argument as RayCastObstacle, or when lo > hi on an axis.
 */
double RayCastBoxInterior(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi,
                          const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                          double max_range_m);

/**
 * The nearest hit among the world's active obstacles (of `targets`) at its current time.
 * @return t ∈ [0, max_range_m] as RayCastObstacle.
 * @throws std::invalid_argument as RayCastObstacle.
 */
double RayCast(const World& world, const Eigen::Vector3d& origin,
               const Eigen::Vector3d& direction, double max_range_m,
               RayTargets targets = RayTargets::kAll);

/**
 * Shapes frozen at fixed poses, prepared for many casts (local frames and bounding spheres
 * precomputed): build it once per episode from the static obstacles, which do not move.
 * Answers exactly what RayCastObstacle answers for each shape (the same arithmetic).
 * Const methods are thread-safe.
 *
 * Spatial index (DESIGN §15): FromWorld shares the World's static-obstacle hierarchy (or builds
 * one, BuildIndex), so that a cast examines only the shapes whose world-frame box the ray (or,
 * for CastMany, the ball of the range) reaches, in the order Add gave them: the same minimum,
 * bit for bit, as examining every shape (set_indexed(false)), since a shape whose box lies
 * beyond the range cannot be hit within it. Shapes added after the index was built are
 * examined every time until BuildIndex is called again; scenes of fewer than
 * World::kIndexMinObstacles shapes examine every shape.
 */
class RayScene {
 public:
  /** An empty scene: every cast misses. */
  RayScene() = default;

  /** The world's active obstacles of `targets`, at the world's current time. */
  static RayScene FromWorld(const World& world, RayTargets targets);

  /** Adds `obstacle` (shape and rotation) centred at `center`. */
  void Add(const Obstacle& obstacle, const Eigen::Vector3d& center);

  /** Number of shapes. */
  int size() const { return static_cast<int>(shapes_.size()); }

  /** Builds the spatial index over every shape added so far. */
  void BuildIndex();
  /**
   * For tests and benchmarks: with `on` (the default), casts use the index where there is one;
   * without it, every shape is examined. The ranges are the same bit for bit. Copies keep it.
   */
  void set_indexed(bool on) { indexed_ = on; }
  /** Whether casts use the index (set_indexed). */
  bool indexed() const { return indexed_; }

  /**
   * The nearest hit of one ray, t ∈ [0, max_range_m].
   * @throws std::invalid_argument as RayCastObstacle.
   */
  double Cast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
              double max_range_m) const;

  /**
   * Casts directions.size() rays from one origin into ranges_out[0..n), each as Cast. Shapes
   * whose bounding sphere lies farther than max_range_m from the origin are skipped for all
   * rays (they cannot be hit within the range).
   * @throws std::invalid_argument as RayCastObstacle (checked for every direction).
   */
  void CastMany(const Eigen::Vector3d& origin, const std::vector<Eigen::Vector3d>& directions,
                double max_range_m, double* ranges_out) const;

 private:
  struct Prepared {
    ShapeType type = ShapeType::kSphere;
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    Eigen::Matrix3d world_to_local = Eigen::Matrix3d::Identity();
    // Sphere / cylinder radius; box half sizes; cylinder half height.
    double radius = 0.0;
    Eigen::Vector3d half = Eigen::Vector3d::Zero();
    double bounding_radius = 0.0;
    Aabb box;  // world frame, for the index
    std::shared_ptr<const TriangleMesh> mesh;  // a kMesh chunk's triangles, local frame
    std::shared_ptr<const BoxSet> boxes;       // a kBoxSet chunk's boxes, local frame
  };
  // The friends are the free functions above (doxygen would take them for members here).
  /// @cond
  friend double RayCastObstacle(const Obstacle&, const Eigen::Vector3d&, const Eigen::Vector3d&,
                                const Eigen::Vector3d&, double);
  friend double RayCast(const World&, const Eigen::Vector3d&, const Eigen::Vector3d&, double,
                        RayTargets);
  /// @endcond
  static Prepared Prepare(const Obstacle& obstacle, const Eigen::Vector3d& center);
  // Distance to the first surface point of `shape` (0 inside), +inf on a miss; no checks.
  static double Hit(const Prepared& shape, const Eigen::Vector3d& origin,
                    const Eigen::Vector3d& direction);
  // The same with the ray in the shape's local frame (ToLocal, DirectionToLocal).
  static double HitLocal(const Prepared& shape, const Eigen::Vector3d& local_origin,
                         const Eigen::Vector3d& local_direction);
  static Eigen::Vector3d ToLocal(const Prepared& shape, const Eigen::Vector3d& origin);
  static Eigen::Vector3d DirectionToLocal(const Prepared& shape, const Eigen::Vector3d& direction);

  // The shapes to examine for a cast, ascending (their order in shapes_): those the index
  // cannot rule out by keep(lo, hi), then every shape added after it was built.
  template <class Keep, class Buffer>
  void Candidates(const Keep& keep, Buffer* out) const;
  // Whether casts go through the index: one is there, it is on, and there are at least
  // World::kIndexMinObstacles shapes (fewer are faster to examine one by one).
  bool UsesIndex() const {
    return index_ && indexed_ && size() >= World::kIndexMinObstacles;
  }

  std::vector<Prepared> shapes_;
  std::shared_ptr<const AabbTree> index_;  // ids: positions in shapes_
  int indexed_count_ = 0;                  // shapes_[0, indexed_count_) are in index_
  bool indexed_ = true;
};

}  // namespace uavnav::geometry
