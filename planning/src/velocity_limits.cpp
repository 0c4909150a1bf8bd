#include "uavnav/planning/velocity_limits.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>
#include <sstream>

#include "uavnav/geometry/config_error.h"

namespace uavnav::planning {
namespace {

// The envelope's rules, stated once: valid() checks them, Validate() names the first broken one.
struct Rule {
  const char* field;
  double VelocityLimits::*value;
  bool (*holds)(double);  // called with a finite value
  const char* message;
};

constexpr Rule kRules[] = {
    {"max_horizontal_speed_mps", &VelocityLimits::max_horizontal_speed_mps,
     [](double v) { return v > 0; }, "must be > 0"},
    {"min_vertical_speed_mps", &VelocityLimits::min_vertical_speed_mps,
     [](double v) { return v <= 0; }, "must be <= 0"},
    {"max_vertical_speed_mps", &VelocityLimits::max_vertical_speed_mps,
     [](double v) { return v > 0; }, "must be > 0"},
};

bool Holds(const Rule& rule, const VelocityLimits& limits) {
  const double v = limits.*rule.value;
  return std::isfinite(v) && rule.holds(v);
}

}  // namespace

bool VelocityLimits::valid() const {
  return std::all_of(std::begin(kRules), std::end(kRules),
                     [this](const Rule& rule) { return Holds(rule, *this); });
}

void VelocityLimits::Validate(const std::string& source, const std::string& key_prefix) const {
  const std::string prefix = key_prefix.empty() ? "" : key_prefix + ".";
  for (const Rule& rule : kRules) {
    if (Holds(rule, *this)) continue;
    std::ostringstream what;
    what << rule.message << ", got " << this->*rule.value;
    throw geometry::ConfigError(source, prefix + rule.field, what.str());
  }
}

Eigen::Vector3d VelocityLimits::Apply(const Eigen::Vector3d& v) const {
  Eigen::Vector3d out = v;
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(out[i])) out[i] = 0.0;
  }
  if (out.z() < min_vertical_speed_mps) {
    // Keep what descent is allowed; the rest of the vertical wish is dropped, not scaled.
    out.z() = min_vertical_speed_mps;
  }
  double scale = 1.0;
  if (std::abs(out.x()) > max_horizontal_speed_mps)
    scale = std::min(scale, max_horizontal_speed_mps / std::abs(out.x()));
  if (std::abs(out.y()) > max_horizontal_speed_mps)
    scale = std::min(scale, max_horizontal_speed_mps / std::abs(out.y()));
  if (out.z() > max_vertical_speed_mps) scale = std::min(scale, max_vertical_speed_mps / out.z());
  return scale * out;
}

Eigen::Vector3d VelocityLimits::FullSpeedAlong(const Eigen::Vector3d& direction) const {
  Eigen::Vector3d d = direction;
  if (!d.allFinite()) return Eigen::Vector3d::Zero();
  if (min_vertical_speed_mps == 0.0 && d.z() < 0.0) d.z() = 0.0;
  double scale = std::numeric_limits<double>::infinity();
  if (d.x() != 0.0) scale = std::min(scale, max_horizontal_speed_mps / std::abs(d.x()));
  if (d.y() != 0.0) scale = std::min(scale, max_horizontal_speed_mps / std::abs(d.y()));
  if (d.z() > 0.0) scale = std::min(scale, max_vertical_speed_mps / d.z());
  if (d.z() < 0.0) scale = std::min(scale, min_vertical_speed_mps / d.z());
  if (!std::isfinite(scale)) return Eigen::Vector3d::Zero();
  return scale * d;
}

}  // namespace uavnav::planning
