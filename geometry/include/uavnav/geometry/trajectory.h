#pragma once
/**
 * @file
 * Deterministic, C¹-continuous obstacle trajectories (positions of the shape centre).
 */

#include <string>

#include <Eigen/Core>

#include "uavnav/core/enum_names.h"

namespace uavnav::geometry {

/** The motion kinds of DESIGN §2. */
enum class TrajectoryType {
  kStatic,      ///< fixed position
  kCircular,    ///< circle in a coordinate plane
  kHelix,       ///< horizontal circle plus vertical oscillation (the paper's spiral)
  kLissajous,   ///< compound periodic: per-axis sinusoids at integer multiples of one frequency
  kAsymmetric,  ///< ellipse flown with a non-uniform angular rate
  kLineWave,    ///< back and forth along a segment with a perpendicular sinusoidal fluctuation
  kVertical,    ///< up-down oscillation
};

/** The names of the motion kinds in files, in this order. */
const core::EnumNames<TrajectoryType>& TrajectoryTypeNames();

/** "static", "circular", "helix", "lissajous", "asymmetric", "line_wave", "vertical". */
std::string ToString(TrajectoryType type);

/** A coordinate plane for circular and elliptic motion: (u, v) axes xy, xz or yz. */
enum class Plane { kXY, kXZ, kYZ };

/**
 * Parameters of one trajectory; only the fields of `type` are used. Time enters as
 * τ = t + phase_s everywhere. With ω = angular_speed_radps:
 * - static:     p = center
 * - circular:   p = c + r (cos ωτ u + sin ωτ v)
 * - helix:      p = c + r (cos ωτ, sin ωτ, 0) + (0, 0, A sin(n ωτ)), n = vertical_cycles
 * - lissajous:  p_i = c_i + a_i sin(m_i ωτ + δ_i), m = multipliers, δ = axis_phase_rad
 * - asymmetric: θ = ωτ + k sin ωτ, p = c + a cos θ u + b sin θ v, k = asymmetry ∈ [0, 1)
 * - line_wave:  s = (1 − cos ωτ)/2, p = A + s (B − A) + W sin(n ωτ) n̂, n̂ ⟂ (B − A)
 * - vertical:   p = c + (0, 0, A sin ωτ)
 * Every dynamic kind is periodic with period 2π/|ω|.
 */
struct TrajectoryParams {
  /** Which motion; selects the fields below that apply. */
  TrajectoryType type = TrajectoryType::kStatic;
  /** Position (static) or centre of the motion, metres. */
  Eigen::Vector3d center_m = Eigen::Vector3d::Zero();
  /** Circle radius (circular, helix), metres. */
  double radius_m = 0.0;
  /** Base angular rate ω, rad/s (all dynamic kinds). */
  double angular_speed_radps = 0.0;
  /** Plane of circular / asymmetric motion. */
  Plane plane = Plane::kXY;
  /** Vertical amplitude A (helix, vertical), metres. */
  double vertical_amplitude_m = 0.0;
  /** Vertical oscillations per revolution (helix). */
  int vertical_cycles = 1;
  /** Per-axis amplitudes (lissajous), metres. */
  Eigen::Vector3d amplitude_m = Eigen::Vector3d::Zero();
  /** Per-axis integer frequency multipliers (lissajous). */
  Eigen::Vector3i multipliers = Eigen::Vector3i::Ones();
  /** Per-axis phase angles δ (lissajous), radians. */
  Eigen::Vector3d axis_phase_rad = Eigen::Vector3d::Zero();
  /** Ellipse semi-axes a, b along (u, v) (asymmetric), metres. */
  Eigen::Vector2d semi_axes_m = Eigen::Vector2d::Zero();
  /** Angular-rate modulation k ∈ [0, 1) (asymmetric). */
  double asymmetry = 0.0;
  /** Segment end points A and B (line_wave), metres. */
  Eigen::Vector3d segment_start_m = Eigen::Vector3d::Zero();
  /** Segment end point B (line_wave), metres. */
  Eigen::Vector3d segment_end_m = Eigen::Vector3d::Zero();
  /** Perpendicular fluctuation amplitude W (line_wave), metres. */
  double wave_amplitude_m = 0.0;
  /** Fluctuations per back-and-forth period (line_wave). */
  int wave_cycles = 1;
  /** Time offset added to t, seconds. */
  double phase_s = 0.0;
};

/** A trajectory: position and analytic velocity of the shape centre at time t. */
class Trajectory {
 public:
  /** A static trajectory at the origin. */
  Trajectory() = default;
  /** Precomputes the derived quantities (line_wave's normal). Parameters must be valid. */
  explicit Trajectory(const TrajectoryParams& params);

  /** Centre position at time t (seconds), metres. */
  Eigen::Vector3d Position(double t) const;
  /** Centre velocity at time t, m/s (the exact derivative of Position). */
  Eigen::Vector3d Velocity(double t) const;
  /** Period in seconds; 0 for a static trajectory. */
  double period_s() const;
  /** True unless static. */
  bool is_dynamic() const { return params_.type != TrajectoryType::kStatic; }
  /** The same motion with another phase offset. */
  Trajectory WithPhase(double phase_s) const;
  /**
   * The same curve flown `scale` times as fast (scale > 0): Position'(t) = Position(scale·t)
   * for the current phase (the angular speed times scale, the phase divided by it).
   */
  Trajectory WithSpeedScale(double scale) const;
  /**
   * Centre of a sphere that contains Position(t) for every t and every phase, metres (the
   * motion's centre; the segment's midpoint for line_wave; the position when static).
   */
  Eigen::Vector3d SweepCenter() const;
  /**
   * Radius of that sphere, metres, from the parameters in closed form: circular r, helix
   * √(r² + A²), lissajous |amplitude|, asymmetric max(a, b), line_wave |B − A|/2 + |W|,
   * vertical |A|, static 0.
   */
  double SweepRadius() const;
  /**
   * An upper bound on |Velocity(t)| over all t, m/s, in closed form: circular |rω|, helix
   * |ω|·√(r² + (nA)²), lissajous |ω|·|(m_i a_i)|, asymmetric |ω|(1 + |k|)·max(a, b),
   * line_wave |ω|(|B − A|/2 + n|W|), vertical |Aω|, static 0.
   */
  double SpeedBound() const;

  /** The parameters it was made from. */
  const TrajectoryParams& params() const { return params_; }

 private:
  TrajectoryParams params_;
  Eigen::Vector3d wave_normal_ = Eigen::Vector3d::UnitZ();  // line_wave's n̂
};

}  // namespace uavnav::geometry
