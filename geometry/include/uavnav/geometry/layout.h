#pragma once
/**
 * @file
 * Procedural layouts (DESIGN §9): a scenario's `layout:` section, and the generator that
 * turns (scenario, layout index) into a fixed scenario, deterministically and portably.
 *
 * Algorithm of SampleLayout, one attempt after another (at most max_attempts):
 *  1. the area (AreaSpec: the bounds, when given); start and goal: the mission (MissionSpec)
 *     in that area, or uniform in their boxes, or the file's points;
 *  2. the static obstacles of every kind (file order sphere, box, cylinder): count (or its
 *     density per 100 m of the start–goal distance), size and
 *     rpy uniform in their ranges; centre at a uniform fraction `along` of the start→goal
 *     segment, offset horizontally perpendicular to it by U(−half_width, half_width) and
 *     vertically by U(vertical) (or at an absolute altitude U(z) when the kind gives one);
 *  3. static checks: at least `cutting_static` static obstacles come closer to the segment
 *     than uav_radius + safety_distance (sampled every 5 cm: a sampled distance is an upper
 *     bound of the true one, so a counted cut is a real cut); start and goal keep
 *     endpoint_clearance from every static obstacle; then the path check (a callback, see
 *     LayoutPathCheck) on the static obstacles alone. A failure starts a new attempt;
 *  4. the moving obstacles: count uniform; trajectory kinds dealt from shuffled rounds of the
 *     listed kinds (so every kind appears once before any repeats); shape by weight; motion
 *     centred on the corridor as in 2; every parameter uniform in its range; the angular speed
 *     set so that the trajectory's peak speed equals a uniform draw from `speed`. Each moving
 *     obstacle is redrawn (at most max_attempts times) until, sampled at samples_per_period
 *     points over one period, its centre comes within dynamic_line_distance of the segment
 *     and start and goal keep endpoint_clearance from its surface. The clearance bound holds
 *     between samples too: the sampled minimum must exceed it by v_max·period / (2·samples).
 * With `map` (layout_map.h), step 1 takes the area from the map's own stream and step 2 starts
 * from the map's obstacles. With `dynamic.groups`, a moving obstacle may lead a group: its
 * copies, shifted sideways, fly the same motion with the same phase (drawn by the layout).
 * Every draw comes from a SplitMix64 stream of (layout.seed, layout index) mapped to [0, 1)
 * by its top 53 bits and to integers by rejection (no std:: distributions), so a layout is the
 * same on every machine and thread count. What the path check accepts depends on its
 * implementation (planning's is an OMPL RRT* run with an iteration budget and fixed seeds).
 */

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "uavnav/geometry/shape.h"
#include "uavnav/geometry/trajectory.h"

namespace uavnav::geometry {

class Scenario;
struct MapSpec;

/** An inclusive range [min, max] of a real parameter (min == max: a fixed value). */
struct Range {
  /** Lower end. */
  double min = 0.0;
  /** Upper end (>= min). */
  double max = 0.0;
};

/** An inclusive range [min, max] of an integer parameter. */
struct IntRange {
  /** Lower end. */
  int min = 0;
  /** Upper end (>= min). */
  int max = 0;
};

/** A per-axis range: each component uniform in [min_i, max_i]. */
struct BoxRange {
  /** Lower ends, per axis. */
  Eigen::Vector3d min = Eigen::Vector3d::Zero();
  /** Upper ends, per axis (each >= its min). */
  Eigen::Vector3d max = Eigen::Vector3d::Zero();
};

/** Shape size ranges (which fields apply depends on `shape`). */
struct ShapeRange {
  /** Which shape the sizes are drawn for. */
  ShapeType shape = ShapeType::kSphere;
  /** Sphere and cylinder radius, metres. */
  Range radius_m;
  /** Cylinder height, metres. */
  Range height_m;
  /** Box full edge lengths, metres. */
  BoxRange box_size_m;
};

/** One kind of static obstacle: one shape's entry under `layout.static`. */
struct StaticKindSpec {
  /** The shape and its size ranges. */
  ShapeRange size;
  /** How many per layout (when per_100m is absent). */
  IntRange count;
  /**
   * Density instead of a count: obstacles per 100 m of the start–goal distance L, drawn as
   * u ~ U(per_100m) and rounded stochastically (floor(u·L/100) plus one with the fractional
   * part's probability), so that long missions are as crowded as short ones.
   */
  std::optional<Range> per_100m;
  /** Orientation roll, pitch, yaw in degrees (default 0). */
  BoxRange rpy_deg;
  /** Absolute centre altitude, metres; absent: the corridor's vertical offset. */
  std::optional<Range> z_m;
};

/** One shape of moving obstacle: one entry under `layout.dynamic.shapes`. */
struct DynamicShapeSpec {
  /** The shape and its size ranges. */
  ShapeRange size;
  /** Relative frequency (> 0). */
  double weight = 1.0;
};

/** One trajectory kind of the moving obstacles: one entry under `layout.dynamic.trajectories`. */
struct TrajectoryKindSpec {
  /** The trajectory type; selects the ranges below that apply. */
  TrajectoryType type = TrajectoryType::kCircular;
  /** Peak speed of the centre over a period, m/s. */
  Range speed_mps;
  /** Circle radius (circular, helix), metres. */
  Range radius_m;
  /** Planes drawn from (circular, asymmetric); default xy. */
  std::vector<Plane> planes;
  /** Vertical amplitude (helix: vertical_amplitude; vertical: amplitude), metres. */
  Range vertical_amplitude_m;
  /** Vertical oscillations per revolution (helix). */
  IntRange vertical_cycles{1, 1};
  /** Per-axis amplitudes (lissajous), metres. */
  BoxRange amplitude_m;
  /** Largest per-axis frequency multiplier (lissajous), each axis uniform in 1..max. */
  int max_multiplier = 1;
  /** Ellipse semi-axes (asymmetric): [0] along u, [1] along v, metres. */
  Range semi_axis_u_m;
  /** The semi-axis along v (asymmetric), metres. */
  Range semi_axis_v_m;
  /** Angular-rate modulation (asymmetric), in [0, 1). */
  Range asymmetry;
  /** Segment length (line_wave), metres; the segment is centred on the corridor point. */
  Range length_m;
  /** Perpendicular fluctuation amplitude (line_wave), metres. */
  Range wave_amplitude_m;
  /** Fluctuations per back-and-forth (line_wave). */
  IntRange wave_cycles{1, 1};
  /**
   * Direction of the segment (line_wave), degrees counterclockwise from the start→goal
   * direction in the horizontal plane: about 0 a head-on flow along the mission, about 90 a
   * crossing one; absent: uniform over the circle.
   */
  std::optional<Range> heading_deg;
  /** The entry's name under `trajectories` (its type, or any name with a `type:` key). */
  std::string name;
};

/**
 * Groups of moving obstacles that move together (`layout.dynamic.groups`): a drawn moving
 * obstacle leads a group with probability `probability`; its members are copies of it (shape,
 * motion and phase) whose centres are shifted by multiples of `spacing` alternately to either
 * side, horizontally perpendicular to the leader's velocity at t = 0. With groups the layout
 * draws every moving obstacle's phase (uniform over its period; a group shares its leader's),
 * so the file must set episode.random_phase: false.
 */
struct GroupSpec {
  /** Probability that a moving obstacle leads a group, in [0, 1]. */
  double probability = 0.0;
  /** Group size including the leader (capped by the obstacles still to draw). */
  IntRange size{2, 2};
  /** Distance between the centres of neighbouring members, metres. */
  Range spacing_m{4.0, 4.0};
};

/** Where obstacle centres are placed: around the start→goal segment. */
struct CorridorSpec {
  /** Fraction of the segment, in [0, 1]. */
  Range along{0.0, 1.0};
  /** Horizontal offset perpendicular to the segment, uniform in ±half_width_m, metres. */
  double half_width_m = 0.0;
  /** Vertical offset from the segment point, metres. */
  Range vertical_m;
};

/** What every generated layout satisfies (DESIGN §2 and §9). */
struct LayoutConstraints {
  /** At least this many static obstacles come closer to the segment than uav + safety. */
  int cutting_static = 0;
  /** Every moving obstacle's centre comes within this distance of the segment, metres. */
  double dynamic_line_distance_m = 3.0;
  /** Start and goal keep this clearance (point to surface) from every obstacle, always, m. */
  double endpoint_clearance_m = 4.0;
  /** The safety distance of the cut test and of the path check, metres. */
  double safety_distance_m = 2.0;
  /** UAV sphere radius of the cut test and of the path check, metres. */
  double uav_radius_m = 0.3;
  /** Require the path check (a LayoutPathCheck must then be given). */
  bool path_check = true;
  /**
   * The path check's vertical envelope: false plans climbing-only paths (the paper's UAV
   * cannot descend), true allows descents. It belongs to the scenario, not to a method's env,
   * so that every method flies the same layouts for a seed.
   */
  bool descent = false;
  /** Samples per period for the moving obstacles' checks. */
  int samples_per_period = 2000;
};

/**
 * The flight area drawn per layout (`layout.area`): the layout's bounds are
 * [bounds.min, bounds.min + size], each size component uniform in [size_min, size_max]; the
 * file's bounds hold the largest area.
 */
struct AreaSpec {
  /** The area's size per axis, metres. */
  BoxRange size_m;
};

/**
 * Start and goal drawn anywhere in the layout's area (`layout.mission`), in every horizontal
 * direction, climbing or descending: the distance d ~ U(distance) (its upper end clipped to
 * what the area holds), the altitude change ~ U(−min(d, H), min(d, H)) with H the altitude
 * range's width, a uniform heading, then the start uniform where both ends fit (redrawn until
 * they do).
 */
struct MissionSpec {
  /** Start–goal distance, metres. */
  Range distance_m{15.0, 1e9};
  /** Absolute altitude range of start and goal, metres (clipped to the area's ceiling − margin). */
  Range altitude_m{2.0, 1e9};
  /** Horizontal distance of start and goal from the area's walls and ceiling, metres. */
  double margin_m = 5.0;
};

/** A scenario's `layout:` section, validated (keys in docs/layouts.md and configs/scenarios). */
struct LayoutSpec {
  /** Stream salt: two files with different seeds share no layout. */
  uint64_t seed = 0;
  /** Episode seed s flies layout s / episodes_per_layout. */
  uint64_t episodes_per_layout = 1;
  /** Attempts per layout (static set and path) and per moving obstacle. */
  int max_attempts = 200;
  /** Start and goal boxes; absent: the file's start / goal (or the mission's). */
  std::optional<BoxRange> start;
  /** The goal box; absent: the file's goal. */
  std::optional<BoxRange> goal;
  /** The area drawn per layout; absent: the file's bounds. */
  std::optional<AreaSpec> area;
  /** Start and goal drawn in the area; absent: the start / goal boxes or the file's points. */
  std::optional<MissionSpec> mission;
  /** Where obstacle centres go. */
  CorridorSpec corridor;
  /** The static obstacle kinds, in the order sphere, box, cylinder. */
  std::vector<StaticKindSpec> static_kinds;
  /** Generated moving obstacles per layout (beside the file's own), when no density is given. */
  IntRange dynamic_count;
  /** Moving obstacles per 100 m of start–goal distance instead (as StaticKindSpec::per_100m). */
  std::optional<Range> dynamic_per_100m;
  /** The moving obstacles' shapes, drawn by weight. */
  std::vector<DynamicShapeSpec> dynamic_shapes;
  /** The moving obstacles' trajectory kinds. */
  std::vector<TrajectoryKindSpec> trajectories;
  /** Groups of moving obstacles; absent: every moving obstacle alone (phases from the episode). */
  std::optional<GroupSpec> dynamic_groups;
  /** Obstacles over the whole area, several missions per map (layout_map.h); null: none. */
  std::shared_ptr<const MapSpec> map;
  /** What every layout satisfies. */
  LayoutConstraints constraints;
  /** The scenario file (for error messages). */
  std::string source;
};

/**
 * Decides whether the UAV sphere (constraints.uav_radius_m) can get from the candidate's start
 * to its goal keeping constraints.safety_distance_m from its static obstacles (the candidate
 * holds only those). Must be deterministic and thread-safe. planning::MakeLayoutPathCheck()
 * is the project's (OMPL RRT*); geometry does not depend on planning, hence the callback.
 */
using LayoutPathCheck =
    std::function<bool(const std::shared_ptr<const Scenario>& candidate, const LayoutConstraints&)>;

/** The layout index of an episode seed: seed / episodes_per_layout (0 without a layout). */
uint64_t LayoutIndex(const Scenario& scenario, uint64_t episode_seed);

/**
 * Generates layout `layout_index` of `scenario`: a fixed scenario (no layout section) holding
 * the file's obstacles plus the generated ones, named "<name>[<index>]", with the file's
 * bounds, min_altitude and episode block. Without a layout section, returns a copy.
 * @throws ConfigError("<file>", "layout.constraints.<key>", ...) when no attempt within
 *   max_attempts satisfies that constraint (the one that failed most often).
 * @throws std::invalid_argument when constraints.path_check is set and `path_check` is empty.
 */
std::shared_ptr<const Scenario> SampleLayout(const Scenario& scenario, uint64_t layout_index,
                                             const LayoutPathCheck& path_check);

/**
 * A fixed scenario as YAML that Scenario::FromYaml loads back to the same obstacles, start,
 * goal and episode block (numbers printed with 17 significant digits). The layout section of
 * a generator is not written (export a generated layout instead).
 */
std::string ScenarioToYaml(const Scenario& scenario);

/** Peak centre speed over one period (sampled at `samples` points), m/s. */
double PeakSpeed(const Trajectory& trajectory, int samples = 2000);

}  // namespace uavnav::geometry
