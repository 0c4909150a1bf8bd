# Training distribution of whole-area maps (DESIGN §14, issue #32): every map draws its own
# area (80-140 m across, 25-40 m high) and fills all of it with obstacles placed without
# regard to any mission - pillar forests, walls with gaps, U-shaped pockets, dead ends,
# overhangs (shelves on a wall) and low ceilings - then flies 10 missions across it, each drawn
# anywhere in the map (every heading, climbing or descending, 20-150 m, start and goal >= 4 m
# from every obstacle at all times, a path at the 2 m safety distance found by the path check,
# at least one obstacle on the straight line), with a few moving obstacles around each mission.
# Layout i flies map i / 10 (map stream of seed 21) with mission i (mission stream of seed 21);
# episode s flies layout s / 2, so 20 episodes a map. maps_test.yaml draws the same
# distribution from seed 22: training never flies a test map. Schema: docs/layouts.md
# ("Maps"), on top of missions_train.yaml's.
name: maps_train
bounds: {min: [0, 0, 0], max: [140, 140, 40]}
min_altitude: 0.5
start: [10, 10, 5]             # replaced by each layout's mission
goal: [30, 30, 10]
episode:
  random_phase: true
layout:
  seed: 21                     # maps_test.yaml: 22
  episodes_per_layout: 2
  max_attempts: 500
  area: {size_min: [80, 80, 25], size_max: [140, 140, 40]}
  mission: {distance: [20, 150], altitude: [2, 20], margin: 5}
  map:
    missions_per_map: 10
    spacing: 3                 # between two features' footprints, m
    forests: {per_ha: [2, 3], radius: [8, 15], pillars: [6, 14], pillar_radius: [0.5, 1.5],
              height: [15, 45], gap: 5}
    walls: {per_ha: [2, 3], length: [30, 55], thickness: [0.6, 1.2], height: [10, 45],
            gaps: [1, 3], gap_width: [6, 9]}
    pockets: {per_ha: [1.2, 2], width: [8, 14], depth: [8, 14], thickness: [0.6, 1.0],
              height: [10, 45]}
    dead_ends: {per_ha: [0.8, 1.5], width: [6, 9], depth: [15, 25], thickness: [0.6, 1.0],
                height: [12, 45]}
    overhangs: {per_ha: [0.7, 1.2], length: [12, 25], reach: [8, 15], thickness: [1, 2],
                altitude: [5, 10]}
    ceilings: {per_ha: [0.5, 0.9], length: [15, 30], width: [12, 25], clearance: [5, 9]}
  corridor: {along: [0.15, 0.85], half_width: 5, vertical: [-1.5, 1.5]}
  dynamic:
    per_100m: [4, 6]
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
      line_wave: {speed: [0.4, 1.5], length: [8, 18], wave_amplitude: [0.5, 1.2],
                  wave_cycles: [1, 3]}
      vertical: {speed: [0.4, 1.5], amplitude: [2.0, 3.5]}
  constraints:
    cutting_static: 1          # at least one map obstacle on the straight line
    dynamic_line_distance: 3.0
    endpoint_clearance: 4.0
    safety_distance: 2.0
    uav_radius: 0.3
    path_check: true           # RRT* finds a path at the safety distance, climbing or descending
    descent: true
