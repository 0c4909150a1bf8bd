#pragma once
// Helpers shared by the geometry tests: a portable seeded generator and closed-form signed
// distance functions written independently of the library (the truth the tests compare to).

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <random>
#include <string>

#include <Eigen/Core>

#include "uavnav/core/random.h"
#include "uavnav/geometry/scenario.h"

namespace uavnav::test {

/** Uniform draws from a fixed-seed mt19937_64 (no std:: distributions: portable). */
class Rng {
 public:
  explicit Rng(uint64_t seed) : engine_(seed) {}
  double Uniform() { return core::UniformUnit(engine_); }
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  bool Coin() { return (engine_() >> 63) != 0; }
  double Sign() { return Coin() ? 1.0 : -1.0; }
  /** A small signed offset of magnitude 10^U(-7, 0) metres. */
  double SmallOffset() { return Sign() * std::pow(10.0, Uniform(-7.0, 0.0)); }

 private:
  std::mt19937_64 engine_;
};

// Closed-form signed distances in the shape's local frame.
inline double SdfSphere(const Eigen::Vector3d& q, double r) { return q.norm() - r; }

inline double SdfBox(const Eigen::Vector3d& q, const Eigen::Vector3d& half) {
  const Eigen::Vector3d e = q.cwiseAbs() - half;
  return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
}

inline double SdfCylinder(const Eigen::Vector3d& q, double r, double half_height) {
  const Eigen::Vector2d e(std::hypot(q.x(), q.y()) - r, std::abs(q.z()) - half_height);
  return e.cwiseMax(0.0).norm() + std::min(e.maxCoeff(), 0.0);
}

/** Signed distance from world point p to obstacle o centred at c (independent of the library). */
inline double TrueSdf(const geometry::Obstacle& o, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& p) {
  const Eigen::Vector3d q = o.rotation.transpose() * (p - c);
  switch (o.shape.type) {
    case geometry::ShapeType::kSphere:
      return SdfSphere(q, o.shape.radius_m);
    case geometry::ShapeType::kBox:
      return SdfBox(q, 0.5 * o.shape.box_size_m);
    case geometry::ShapeType::kCylinder:
      return SdfCylinder(q, o.shape.radius_m, 0.5 * o.shape.height_m);
    case geometry::ShapeType::kMesh:  // map files: tests/geometry/map_file_test.cpp
    case geometry::ShapeType::kBoxSet:
      break;
  }
  return NAN;
}

inline std::string SourceDir() { return UAVNAV_SOURCE_DIR; }

inline std::shared_ptr<const geometry::Scenario> LoadShared(const std::string& relative) {
  return std::make_shared<const geometry::Scenario>(
      geometry::Scenario::LoadFile(SourceDir() + "/" + relative));
}

}  // namespace uavnav::test
