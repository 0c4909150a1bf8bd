#include "uavnav/geometry/triangle_mesh.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "uavnav/geometry/box_set.h"  // RayEntersLocalBox

namespace uavnav::geometry {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Eigen::Vector3d ClosestPointOnSegment(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                      const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  if (!(len2 > 0.0)) return a;
  return a + std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) * ab;
}

}  // namespace

void TriangleMesh::Finalize() {
  bounding_radius_m = 0.0;
  half_extents_m.setZero();
  for (const Eigen::Vector3d& v : vertices) {
    bounding_radius_m = std::max(bounding_radius_m, v.norm());
    half_extents_m = half_extents_m.cwiseMax(v.cwiseAbs());
  }
  origin_to_surface_m = DistanceToMesh(*this, Eigen::Vector3d::Zero(), nullptr);
}

Eigen::Vector3d ClosestPointOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                       const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a;
  const Eigen::Vector3d ac = c - a;
  const Eigen::Vector3d ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;  // vertex region a
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;  // vertex region b
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) {
    const double v = d1 / (d1 - d3);
    return a + v * ab;  // edge ab
  }
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;  // vertex region c
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) {
    const double w = d2 / (d2 - d6);
    return a + w * ac;  // edge ac
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return b + w * (c - b);  // edge bc
  }
  const double sum = va + vb + vc;
  if (!(std::abs(sum) > 0.0) || !std::isfinite(sum)) {
    // Degenerate (collinear) triangle: the nearest of its three edges.
    Eigen::Vector3d best = ClosestPointOnSegment(p, a, b);
    for (const Eigen::Vector3d& q :
         {ClosestPointOnSegment(p, b, c), ClosestPointOnSegment(p, a, c)}) {
      if ((q - p).squaredNorm() < (best - p).squaredNorm()) best = q;
    }
    return best;
  }
  const double denom = 1.0 / sum;
  return a + ab * (vb * denom) + ac * (vc * denom);  // face interior
}

double DistanceToMesh(const TriangleMesh& mesh, const Eigen::Vector3d& p,
                      Eigen::Vector3d* nearest) {
  double best2 = kInf;
  Eigen::Vector3d best_point = Eigen::Vector3d::Zero();
  const auto& v = mesh.vertices;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = v[t[0]];
    const Eigen::Vector3d& b = v[t[1]];
    const Eigen::Vector3d& c = v[t[2]];
    // The triangle's box is a cheap lower bound: skip triangles that cannot be nearer.
    const Eigen::Vector3d lo = a.cwiseMin(b).cwiseMin(c);
    const Eigen::Vector3d hi = a.cwiseMax(b).cwiseMax(c);
    const Eigen::Vector3d out = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
    if (out.squaredNorm() > best2) continue;
    const Eigen::Vector3d q = ClosestPointOnTriangle(p, a, b, c);
    const double d2 = (q - p).squaredNorm();
    if (d2 < best2) {
      best2 = d2;
      best_point = q;
    }
  }
  if (nearest) *nearest = best_point;
  return std::sqrt(best2);
}

double RayHitMesh(const TriangleMesh& mesh, const Eigen::Vector3d& q, const Eigen::Vector3d& e) {
  // A ray that misses the chunk's box (grown by 1 µm for rounding) misses every triangle.
  if (RayEntersLocalBox(mesh.half_extents_m.array() + 1e-6, q, e) == kInf) return kInf;
  double best = kInf;
  const auto& v = mesh.vertices;
  for (const Eigen::Vector3i& t : mesh.triangles) {
    const Eigen::Vector3d& a = v[t[0]];
    const Eigen::Vector3d e1 = v[t[1]] - a;
    const Eigen::Vector3d e2 = v[t[2]] - a;
    const Eigen::Vector3d h = e.cross(e2);
    const double det = e1.dot(h);
    if (det == 0.0 || !std::isfinite(det)) continue;
    const double inv = 1.0 / det;
    const Eigen::Vector3d s = q - a;
    const double u = s.dot(h) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Eigen::Vector3d r = s.cross(e1);
    const double w = e.dot(r) * inv;
    if (w < 0.0 || u + w > 1.0) continue;
    const double dist = e2.dot(r) * inv;
    if (dist >= 0.0 && dist < best) best = dist;
  }
  return best;
}

}  // namespace uavnav::geometry
