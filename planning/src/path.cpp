#include "uavnav/planning/path.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace uavnav::planning {

double PathLength(const Path& path) {
  double length = 0.0;
  for (size_t i = 1; i < path.size(); ++i) length += (path[i] - path[i - 1]).norm();
  return length;
}

Eigen::Vector3d PathPointAt(const Path& path, double s) {
  if (path.size() == 1 || s <= 0.0) return path.front();
  for (size_t i = 1; i < path.size(); ++i) {
    const double segment = (path[i] - path[i - 1]).norm();
    if (s <= segment) {
      return segment > 0.0 ? Eigen::Vector3d(path[i - 1] + (s / segment) * (path[i] - path[i - 1]))
                           : path[i];
    }
    s -= segment;
  }
  return path.back();
}

double ProjectOntoPath(const Path& path, const Eigen::Vector3d& p, double s_min, double s_max) {
  if (path.size() == 1) return 0.0;
  double best_s = std::max(0.0, s_min);
  double best_d2 = std::numeric_limits<double>::infinity();
  double s0 = 0.0;
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d a = path[i - 1];
    const Eigen::Vector3d ab = path[i] - a;
    const double segment = ab.norm();
    const double s1 = s0 + segment;
    if (s1 >= s_min && s0 <= s_max) {
      // Closest point on the segment, restricted to the part inside [s_min, s_max].
      const double lo = std::max(0.0, s_min - s0);
      const double hi = std::min(segment, s_max - s0);
      double u = segment > 0.0 ? (p - a).dot(ab) / segment : 0.0;
      u = std::clamp(u, lo, std::max(lo, hi));
      const Eigen::Vector3d q = segment > 0.0 ? Eigen::Vector3d(a + (u / segment) * ab) : a;
      const double d2 = (p - q).squaredNorm();
      if (d2 < best_d2) {
        best_d2 = d2;
        best_s = s0 + u;
      }
    }
    s0 = s1;
  }
  return best_s;
}

Path SamplePath(const Path& path, double step_m) {
  Path out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    const Eigen::Vector3d d = path[i] - path[i - 1];
    const int n = std::max(1, static_cast<int>(std::ceil(d.norm() / step_m)));
    for (int k = 1; k <= n; ++k) out.push_back(path[i - 1] + (static_cast<double>(k) / n) * d);
  }
  return out;
}

}  // namespace uavnav::planning
