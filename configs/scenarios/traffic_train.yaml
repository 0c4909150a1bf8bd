# Training distribution of dense, fast traffic (DESIGN §14, issue #32): missions as in
# missions_train.yaml (every heading, climbing or descending, here 40-150 m) crossed by 20-40
# moving obstacles per 100 m of mission, up to 2.5 m/s (the UAV's horizontal limit is 1.5 m/s):
# crossing flows (back and forth across the line), head-on flows (back and forth along it),
# circling and wandering traffic, and groups of 2-4 that move together (a third of the draws
# lead one). Start and goal keep 4 m from every obstacle at all times; a few static obstacles
# stand around the line, and a path at the safety distance past them exists. The layout draws
# every moving obstacle's phase (a group shares its leader's), so each episode is its own
# layout (episodes_per_layout 1, episode.random_phase false). Stream 31; traffic_test.yaml
# draws from stream 32. Schema: docs/layouts.md ("Traffic").
name: traffic_train
bounds: {min: [0, 0, 0], max: [140, 140, 40]}
min_altitude: 0.5
start: [10, 10, 5]             # replaced by each layout's mission
goal: [30, 30, 10]
episode:
  random_phase: false          # the layout draws the phases (groups move together)
layout:
  seed: 31                     # traffic_test.yaml: 32
  episodes_per_layout: 1
  max_attempts: 500
  area: {size_min: [60, 60, 20], size_max: [140, 140, 40]}
  mission: {distance: [40, 150], altitude: [3, 25], margin: 5}
  corridor: {along: [0.15, 0.85], half_width: 5, vertical: [-3, 3]}
  static:
    cylinder: {per_100m: [1, 1.5], radius: [1.5, 2.5], height: [60, 80]}
    box: {per_100m: [1, 1.5], size_min: [4, 2, 8], size_max: [8, 4, 12], rpy_min: [0, 0, 0],
          rpy_max: [0, 0, 90]}
  dynamic:
    per_100m: [20, 40]
    groups: {probability: 0.33, size: [2, 4], spacing: [4, 6]}
    shapes:
      sphere: {weight: 6, radius: [0.8, 1.5]}
      cylinder: {weight: 1, radius: [0.8, 1.0], height: [1.5, 2.0]}
      box: {weight: 1, size_min: [1.2, 1.2, 1.2], size_max: [2.0, 2.0, 2.0]}
    trajectories:
      crossing: {type: line_wave, speed: [1.0, 2.5], length: [20, 40], heading: [70, 110],
                 wave_amplitude: [0, 0.8], wave_cycles: [1, 2]}
      head_on: {type: line_wave, speed: [1.0, 2.5], length: [14, 30], heading: [-15, 15],
                wave_amplitude: [0, 0.8], wave_cycles: [1, 2]}
      circular: {speed: [0.6, 2.5], radius: [2.5, 5.0], planes: [xy, xz]}
      lissajous: {speed: [0.6, 2.5], amplitude_min: [2.0, 2.0, 0.5],
                  amplitude_max: [4.0, 4.0, 1.5], max_multiplier: 2}
      helix: {speed: [0.6, 2.5], radius: [2.5, 4.0], vertical_amplitude: [1.0, 2.5],
              vertical_cycles: [1, 2]}
  constraints:
    cutting_static: 0          # the traffic is the difficulty; static obstacles only stand by
    dynamic_line_distance: 3.0
    endpoint_clearance: 4.0
    safety_distance: 2.0
    uav_radius: 0.3
    path_check: true
    descent: true
