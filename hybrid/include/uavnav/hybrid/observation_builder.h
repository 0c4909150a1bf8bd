#pragma once
/**
 * @file
 * The policy's observation from a perceived state (the layouts of DESIGN §3 and §9).
 */

#include <Eigen/Core>
#include <vector>

#include "uavnav/geometry/ray_cast.h"
#include "uavnav/geometry/world.h"
#include "uavnav/hybrid/env_config.h"
#include "uavnav/hybrid/perceived_state.h"
#include "uavnav/policy/environment.h"

namespace uavnav::hybrid {

/**
 * Writes the observation of EnvConfig::observation from a PerceivedState (the layouts are
 * listed on UavNavEnv) and keeps the observation's frame (ActionFrame: the goal-aligned heading
 * of `egocentric`, held while the goal is within 0.5 m horizontally; else the world frame).
 *
 * It reads the state's own estimate, its observation obstacles (PerceivedState::nearest), the
 * goal, and casts the rays against the map's static obstacles (prepared once per Reset) and
 * the flight volume's walls. The simulator, the flight stack and the ROS node write every
 * observation with it. Not thread-safe (one per flight); Write is const.
 */
class ObservationBuilder {
 public:
  /** The observation's velocity normaliser, m/s (the policy's per-axis horizontal limit). */
  static constexpr double kSpeedScale = 1.5;
  /** Elevation of the two inclined rings of rays, degrees. */
  static constexpr double kRayElevationDeg = 35.0;

  /**
   * The ray observations' unit directions, world frame, in observation order: 16 horizontal
   * at azimuth 22.5°·k from +x toward +y (k = 0..15); 8 at +35° elevation at azimuth 45°·k;
   * 8 at −35° at azimuth 45°·k; +z; −z.
   */
  static const std::vector<Eigen::Vector3d>& RayDirections();
  /** 15 (paper15), 27 (extended27), 61 (rays) or 59 (egocentric, egocentric_world). */
  static int Dim(ObservationType type);

  /** A builder for `config`'s observation (validated by the caller). */
  explicit ObservationBuilder(const EnvConfig& config);

  /**
   * A new flight: the context's flight volume (the walls the rays see) and observation origin
   * and size (paper15, extended27, rays: (p − origin) / size, the goal vector / the largest
   * edge), the static obstacles of `map` for the rays (they do not move), and the world frame.
   */
  void Reset(const geometry::World& map, const FlightContext& context);

  /** Turns the frame toward the goal (`egocentric`; unless it is within 0.5 m horizontally). */
  void UpdateFrame(const PerceivedState& state);

  /** Writes the observation of `state` into out (sized dim() by the caller). */
  void Write(const PerceivedState& state, policy::Observation* out) const;

  /** The observation's length. */
  int dim() const { return Dim(config_.observation); }
  /** The current frame (actions are read in it). */
  const ActionFrame& frame() const { return frame_; }
  /** Whether the observation lists the nearest moving obstacles (and sees statics by rays). */
  bool reads_moving_obstacles() const { return ReadsRays(config_.observation); }

 private:
  // The obstacle block for the state's nearest obstacles: vectors at [vectors_at, +9), relative
  // velocities at [velocities_at, +9) unless velocities_at < 0, turned into the frame when
  // `turned`.
  void WriteObstacles(const PerceivedState& state, int vectors_at, int velocities_at, bool turned,
                      policy::Observation* out) const;
  // The rays along `directions` into [at, at + kRayCount).
  void WriteRays(const PerceivedState& state, const std::vector<Eigen::Vector3d>& directions,
                 int at, policy::Observation* out) const;
  void WriteEgocentric(const PerceivedState& state, policy::Observation* out) const;

  EnvConfig config_;
  FlightVolume volume_;
  Eigen::Vector3d position_origin_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d position_scale_ = Eigen::Vector3d::Ones();  // 1 / area size
  double goal_scale_ = 1.0;                                   // 1 / largest area edge
  geometry::RayScene static_rays_;
  ActionFrame frame_;
  std::vector<Eigen::Vector3d> frame_rays_;  // RayDirections() turned into the frame, world coords
};

}  // namespace uavnav::hybrid
