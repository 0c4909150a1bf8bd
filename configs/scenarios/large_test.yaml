# Held-out test suite of large maps (DESIGN §15, issue #33): every map draws its own area,
# 0.5-1 km across and 40-60 m high, and fills all of it with the maps suites' features (pillar
# forests, walls with gaps, U-shaped pockets, dead ends, overhangs, low ceilings; configs/
# scenarios/maps_test.yaml) at their densities per hectare - about 500-5000 static obstacles a
# map - then flies 10 missions across it, each drawn anywhere in the map (every heading,
# climbing or descending, 200 m - 1 km) with 25-50 moving obstacles per 100 m of mission around
# it (50-500 a mission). Flown with a time budget that follows the mission
# (configs/env/navigator_large.yaml: time_budget_factor). Layout i flies map i / 10 with
# mission i; episode s flies layout s / 2.
name: large_test
bounds: {min: [0, 0, 0], max: [1000, 1000, 60]}
min_altitude: 0.5
start: [10, 10, 5]             # replaced by each layout's mission
goal: [30, 30, 10]
episode:
  random_phase: true
layout:
  seed: 42                     # large_train.yaml: 41 (held out: training never flies this stream)
  episodes_per_layout: 2
  max_attempts: 500
  area: {size_min: [500, 500, 40], size_max: [1000, 1000, 60]}
  mission: {distance: [200, 1000], altitude: [2, 30], margin: 10}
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
    per_100m: [25, 50]         # 50-500 along a 200 m - 1 km mission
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
