# Training distribution of missions and areas (DESIGN §9 "Missions and areas", issue #22): every
# layout draws its own flight area (40-160 m across, 20-50 m high), a mission anywhere in it
# (start and goal in every horizontal direction, climbing or descending, 15 m to the area's
# diagonal apart) and obstacles whose counts scale with the mission's length (per 100 m of the
# start-goal distance, the density of paper_test: 5 static and 7-8 moving over 57 m). Layout
# stream 11; missions_test.yaml draws the same distribution from stream 12, so training never
# flies a test layout. Schema: generated_train.yaml's header, plus
#   area                  size_min / size_max: the layout's bounds are [bounds.min, bounds.min +
#                         size], each size component uniform in its range (within the file's bounds)
#   mission               distance (start-goal, m), altitude (absolute range of start and goal, m),
#                         margin (from the walls and the ceiling, m); replaces start/goal boxes
#   <kind>.per_100m       a density instead of count: obstacles per 100 m of the start-goal distance,
#                         stochastically rounded
#   constraints.descent   the path check may descend (true here: goals lower than their start exist)
name: missions_train
bounds: {min: [0, 0, 0], max: [160, 160, 50]}
min_altitude: 0.5
start: [10, 10, 5]             # replaced by each layout's mission
goal: [30, 30, 10]
episode:
  random_phase: true
layout:
  seed: 11                     # missions_test.yaml: 12
  episodes_per_layout: 10
  max_attempts: 500
  area: {size_min: [40, 40, 20], size_max: [160, 160, 50]}
  mission: {distance: [15, 200], altitude: [2, 30], margin: 5}
  corridor: {along: [0.15, 0.9], half_width: 7, vertical: [-1.5, 1.5]}
  static:
    cylinder: {per_100m: [3, 4], radius: [2.0, 3.0], height: [60, 80]}
    box: {per_100m: [3, 4], size_min: [5, 2, 8], size_max: [12, 5, 14], rpy_min: [0, 0, 0],
          rpy_max: [0, 0, 90]}
    sphere: {per_100m: [1.5, 2], radius: [2.5, 3.5]}
  dynamic:
    per_100m: [12, 14]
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
    cutting_static: 1          # at least one static obstacle on the line, however short the mission
    dynamic_line_distance: 3.0
    endpoint_clearance: 4.0
    safety_distance: 2.0
    uav_radius: 0.3
    path_check: true           # RRT* finds a path at the safety distance, climbing or descending
    descent: true
