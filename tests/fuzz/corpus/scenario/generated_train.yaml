# Training distribution of procedural layouts (DESIGN §9): every training episode draws its own
# layout (training seeds are hashed 64-bit values, so seed / episodes_per_layout differs per
# episode) from layout stream 1. generated_test.yaml draws the same kind of layouts from stream
# 2, so train and test share no layout whatever the episode seeds; validation during training
# (seeds 500000+) flies layouts 50000+ of this stream, which training episodes practically never
# hit (hashed seeds; a collision has probability ~1e-14 per episode).
# Same start, goal, bounds, obstacle kinds and difficulty class as paper_test.yaml: 5 static
# obstacles (2 cylinders, 2 boxes, 1 sphere; >= 3 cut the start-goal segment) and 7-8 moving ones
# covering the six motion kinds, peak speeds 0.4-1.5 m/s, bounding radii 1-2 m, passing within
# 3 m of the segment; start and goal keep >= 4 m clearance from everything at all times, and
# a climbing path at the 2 m safety distance exists past the static obstacles (OMPL RRT*).
#
# Schema of `layout:` (README "Procedural layouts"; a range is a number or [min, max], a
# per-axis range is <key>_min / <key>_max):
#   seed                  layout stream salt (integer >= 0): files with different seeds share no layout
#   episodes_per_layout   episode seed s flies layout s / episodes_per_layout
#   max_attempts          tries per layout (static set + path check) and per moving obstacle
#   start, goal           optional boxes {min: [x,y,z], max: [x,y,z]}; default: the fixed point
#   corridor              along: fraction range of the start->goal segment where centres go;
#                         half_width: horizontal offset perpendicular to it (+-, m);
#                         vertical: vertical offset range from the segment point (m)
#   static.<shape>        sphere | box | cylinder: count, radius (sphere, cylinder), height
#                         (cylinder), size_min/size_max (box), rpy_min/rpy_max (degrees),
#                         z (absolute centre altitude range; default: the corridor's)
#   dynamic               count; shapes.<shape>: weight + the sizes above;
#                         trajectories.<type>: speed (peak, m/s) and per type:
#                           circular: radius, planes; helix: radius, vertical_amplitude,
#                           vertical_cycles; lissajous: amplitude_min/max, max_multiplier;
#                           asymmetric: semi_axis_u, semi_axis_v, asymmetry, planes;
#                           line_wave: length, wave_amplitude, wave_cycles; vertical: amplitude
#   constraints           cutting_static, dynamic_line_distance, endpoint_clearance,
#                         safety_distance, uav_radius, path_check, samples_per_period
name: generated_train
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [50, 50, 10]
episode:
  random_phase: true           # every moving obstacle of the layout is active, random phases
layout:
  seed: 1                      # generated_test.yaml: 2
  episodes_per_layout: 10
  max_attempts: 500
  corridor: {along: [0.2, 0.85], half_width: 7, vertical: [-1.5, 1.5]}
  static:
    cylinder: {count: 2, radius: [2.5, 3.0], height: [22, 30], z: [11, 15]}
    box: {count: 2, size_min: [5, 2, 10], size_max: [12, 5, 14], rpy_min: [0, 0, 0],
          rpy_max: [0, 0, 90], z: [5, 7]}
    sphere: {count: 1, radius: [2.5, 3.5]}
  dynamic:
    count: [7, 8]
    shapes:
      sphere: {weight: 6, radius: [1.0, 1.8]}
      cylinder: {weight: 1, radius: [1.0, 1.2], height: [1.5, 2.0]}
      box: {weight: 1, size_min: [1.5, 1.5, 1.5], size_max: [2.2, 2.2, 2.2]}
    trajectories:
      circular: {speed: [0.4, 1.5], radius: [2.0, 3.5], planes: [xy, xz]}
      helix: {speed: [0.4, 1.5], radius: [2.0, 3.0], vertical_amplitude: [1.0, 2.5],
              vertical_cycles: [1, 2]}
      lissajous: {speed: [0.4, 1.5], amplitude_min: [1.5, 1.5, 0.5],
                  amplitude_max: [3.0, 3.5, 1.5], max_multiplier: 2}
      asymmetric: {speed: [0.4, 1.5], semi_axis_u: [1.5, 3.0], semi_axis_v: [2.0, 3.5],
                   asymmetry: [0.2, 0.6], planes: [xy]}
      line_wave: {speed: [0.4, 1.5], length: [8, 18], wave_amplitude: [0.5, 1.2],
                  wave_cycles: [1, 3]}
      vertical: {speed: [0.4, 1.5], amplitude: [2.0, 3.5]}
  constraints:
    cutting_static: 3          # static obstacles closer to the segment than uav_radius + safety_distance
    dynamic_line_distance: 3.0 # every moving centre comes this close to the segment, m
    endpoint_clearance: 4.0    # start/goal to every obstacle surface, at all times, m
    safety_distance: 2.0
    uav_radius: 0.3
    path_check: true           # RRT* (climbing only) finds a path at the safety distance
