name: small_layout
bounds: {min: [0, 0, 0], max: [40, 40, 20]}
start: [5, 5, 4]
goal: [35, 35, 8]
episode: {random_phase: true}
layout:
  seed: 3
  episodes_per_layout: 2
  max_attempts: 3
  start: {min: [4, 4, 3], max: [6, 6, 5]}
  corridor: {along: [0.3, 0.7], half_width: 4, vertical: [-1, 1]}
  static:
    cylinder: {count: [0, 1], radius: [1.5, 2.0], height: [10, 14], z: [6, 8]}
    box: {count: 1, size_min: [3, 2, 4], size_max: [5, 3, 6], rpy_min: [0, 0, 0], rpy_max: [0, 0, 45]}
    sphere: {count: 1, radius: [1.5, 2.5]}
  dynamic:
    count: [2, 3]
    shapes:
      sphere: {weight: 3, radius: [0.8, 1.2]}
      box: {weight: 1, size_min: [1, 1, 1], size_max: [1.5, 1.5, 1.5]}
    trajectories:
      circular: {speed: [0.4, 1.0], radius: [1.5, 2.5], planes: [xy, yz]}
      line_wave: {speed: [0.4, 1.0], length: [6, 10], wave_amplitude: [0.3, 0.8], wave_cycles: [1, 2]}
      vertical: {speed: 0.5, amplitude: 1.5}
  constraints:
    cutting_static: 1
    dynamic_line_distance: 3.0
    endpoint_clearance: 3.0
    path_check: true
    samples_per_period: 64
