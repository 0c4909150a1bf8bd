#include "uavnav/geometry/trajectory.h"

#include <cmath>

#include <Eigen/Geometry>

namespace uavnav::geometry {
namespace {

constexpr double kTwoPi = 6.283185307179586476925;

// The (u, v) unit axes of a coordinate plane.
void PlaneAxes(Plane plane, Eigen::Vector3d* u, Eigen::Vector3d* v) {
  *u = plane == Plane::kYZ ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  *v = plane == Plane::kXY ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
}

}  // namespace

const core::EnumNames<TrajectoryType>& TrajectoryTypeNames() {
  static const core::EnumNames<TrajectoryType> names{
      {TrajectoryType::kStatic, "static"},         {TrajectoryType::kCircular, "circular"},
      {TrajectoryType::kHelix, "helix"},           {TrajectoryType::kLissajous, "lissajous"},
      {TrajectoryType::kAsymmetric, "asymmetric"}, {TrajectoryType::kLineWave, "line_wave"},
      {TrajectoryType::kVertical, "vertical"}};
  return names;
}

std::string ToString(TrajectoryType type) { return TrajectoryTypeNames().ToString(type); }

Trajectory::Trajectory(const TrajectoryParams& params) : params_(params) {
  if (params_.type == TrajectoryType::kLineWave) {
    // Horizontal normal to the segment; for a vertical segment, the x axis.
    const Eigen::Vector3d dir = params_.segment_end_m - params_.segment_start_m;
    Eigen::Vector3d n = dir.cross(Eigen::Vector3d::UnitZ());
    if (n.norm() < 1e-9 * std::max(1.0, dir.norm())) n = Eigen::Vector3d::UnitX();
    wave_normal_ = n.normalized();
  }
}

double Trajectory::period_s() const {
  if (!is_dynamic() || params_.angular_speed_radps == 0.0) return 0.0;
  return kTwoPi / std::abs(params_.angular_speed_radps);
}

Trajectory Trajectory::WithPhase(double phase_s) const {
  Trajectory copy = *this;
  copy.params_.phase_s = phase_s;
  return copy;
}

Trajectory Trajectory::WithSpeedScale(double scale) const {
  Trajectory copy = *this;
  copy.params_.angular_speed_radps *= scale;
  copy.params_.phase_s /= scale;
  return copy;
}

Eigen::Vector3d Trajectory::SweepCenter() const {
  if (params_.type == TrajectoryType::kLineWave) {
    return 0.5 * (params_.segment_start_m + params_.segment_end_m);
  }
  return params_.center_m;
}

double Trajectory::SweepRadius() const {
  const TrajectoryParams& q = params_;
  switch (q.type) {
    case TrajectoryType::kStatic:
      return 0.0;
    case TrajectoryType::kCircular:
      return std::abs(q.radius_m);
    case TrajectoryType::kHelix:
      return std::hypot(q.radius_m, q.vertical_amplitude_m);
    case TrajectoryType::kLissajous:
      return q.amplitude_m.norm();
    case TrajectoryType::kAsymmetric:
      return q.semi_axes_m.cwiseAbs().maxCoeff();
    case TrajectoryType::kLineWave:
      return 0.5 * (q.segment_end_m - q.segment_start_m).norm() + std::abs(q.wave_amplitude_m);
    case TrajectoryType::kVertical:
      return std::abs(q.vertical_amplitude_m);
  }
  return 0.0;
}

double Trajectory::SpeedBound() const {
  const TrajectoryParams& q = params_;
  const double w = std::abs(q.angular_speed_radps);
  switch (q.type) {
    case TrajectoryType::kStatic:
      return 0.0;
    case TrajectoryType::kCircular:
      return w * std::abs(q.radius_m);
    case TrajectoryType::kHelix:
      return w * std::hypot(q.radius_m, q.vertical_cycles * q.vertical_amplitude_m);
    case TrajectoryType::kLissajous:
      return w * q.multipliers.cast<double>().cwiseProduct(q.amplitude_m).norm();
    case TrajectoryType::kAsymmetric:
      return w * (1.0 + std::abs(q.asymmetry)) * q.semi_axes_m.cwiseAbs().maxCoeff();
    case TrajectoryType::kLineWave:
      return w * (0.5 * (q.segment_end_m - q.segment_start_m).norm() +
                  std::abs(q.wave_cycles * q.wave_amplitude_m));
    case TrajectoryType::kVertical:
      return w * std::abs(q.vertical_amplitude_m);
  }
  return 0.0;
}

Eigen::Vector3d Trajectory::Position(double t) const {
  const TrajectoryParams& q = params_;
  const double w = q.angular_speed_radps;
  const double tau = t + q.phase_s;
  Eigen::Vector3d u, v;
  switch (q.type) {
    case TrajectoryType::kStatic:
      return q.center_m;
    case TrajectoryType::kCircular:
      PlaneAxes(q.plane, &u, &v);
      return q.center_m + q.radius_m * (std::cos(w * tau) * u + std::sin(w * tau) * v);
    case TrajectoryType::kHelix:
      return q.center_m + Eigen::Vector3d(q.radius_m * std::cos(w * tau),
                                          q.radius_m * std::sin(w * tau),
                                          q.vertical_amplitude_m *
                                              std::sin(q.vertical_cycles * w * tau));
    case TrajectoryType::kLissajous: {
      Eigen::Vector3d p = q.center_m;
      for (int i = 0; i < 3; ++i) {
        p[i] += q.amplitude_m[i] * std::sin(q.multipliers[i] * w * tau + q.axis_phase_rad[i]);
      }
      return p;
    }
    case TrajectoryType::kAsymmetric: {
      PlaneAxes(q.plane, &u, &v);
      const double theta = w * tau + q.asymmetry * std::sin(w * tau);
      return q.center_m + q.semi_axes_m[0] * std::cos(theta) * u +
             q.semi_axes_m[1] * std::sin(theta) * v;
    }
    case TrajectoryType::kLineWave: {
      const double s = 0.5 * (1.0 - std::cos(w * tau));
      return q.segment_start_m + s * (q.segment_end_m - q.segment_start_m) +
             q.wave_amplitude_m * std::sin(q.wave_cycles * w * tau) * wave_normal_;
    }
    case TrajectoryType::kVertical:
      return q.center_m + Eigen::Vector3d(0, 0, q.vertical_amplitude_m * std::sin(w * tau));
  }
  return q.center_m;
}

Eigen::Vector3d Trajectory::Velocity(double t) const {
  const TrajectoryParams& q = params_;
  const double w = q.angular_speed_radps;
  const double tau = t + q.phase_s;
  Eigen::Vector3d u, v;
  switch (q.type) {
    case TrajectoryType::kStatic:
      return Eigen::Vector3d::Zero();
    case TrajectoryType::kCircular:
      PlaneAxes(q.plane, &u, &v);
      return q.radius_m * w * (-std::sin(w * tau) * u + std::cos(w * tau) * v);
    case TrajectoryType::kHelix: {
      const double n = q.vertical_cycles;
      return Eigen::Vector3d(-q.radius_m * w * std::sin(w * tau),
                             q.radius_m * w * std::cos(w * tau),
                             q.vertical_amplitude_m * n * w * std::cos(n * w * tau));
    }
    case TrajectoryType::kLissajous: {
      Eigen::Vector3d d;
      for (int i = 0; i < 3; ++i) {
        const double m = q.multipliers[i];
        d[i] = q.amplitude_m[i] * m * w * std::cos(m * w * tau + q.axis_phase_rad[i]);
      }
      return d;
    }
    case TrajectoryType::kAsymmetric: {
      PlaneAxes(q.plane, &u, &v);
      const double theta = w * tau + q.asymmetry * std::sin(w * tau);
      const double theta_dot = w * (1.0 + q.asymmetry * std::cos(w * tau));
      return theta_dot * (-q.semi_axes_m[0] * std::sin(theta) * u +
                          q.semi_axes_m[1] * std::cos(theta) * v);
    }
    case TrajectoryType::kLineWave: {
      const double n = q.wave_cycles;
      return 0.5 * w * std::sin(w * tau) * (q.segment_end_m - q.segment_start_m) +
             q.wave_amplitude_m * n * w * std::cos(n * w * tau) * wave_normal_;
    }
    case TrajectoryType::kVertical:
      return Eigen::Vector3d(0, 0, q.vertical_amplitude_m * w * std::cos(w * tau));
  }
  return Eigen::Vector3d::Zero();
}

}  // namespace uavnav::geometry
