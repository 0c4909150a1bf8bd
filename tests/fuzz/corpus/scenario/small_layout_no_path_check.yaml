name: small_layout_no_path_check
bounds: {min: [0, 0, 0], max: [30, 30, 15]}
start: [3, 3, 3]
goal: [27, 27, 6]
dynamic_obstacles:
  - {name: d0, shape: sphere, radius: 0.5, trajectory: {type: helix, center: [15, 5, 7], radius: 1, angular_speed: 0.3, vertical_amplitude: 1, vertical_cycles: 2}}
episode: {dynamic_count: 1}
layout:
  seed: 9
  max_attempts: 2
  corridor: {along: [0.2, 0.8], half_width: 3, vertical: [-0.5, 0.5]}
  static:
    sphere: {count: [1, 2], radius: [1.0, 2.0]}
  dynamic:
    count: 1
    shapes:
      cylinder: {weight: 1, radius: [0.5, 0.8], height: [1, 1.5]}
    trajectories:
      helix: {speed: [0.3, 0.6], radius: [1, 2], vertical_amplitude: [0.5, 1], vertical_cycles: [1, 2]}
      lissajous: {speed: [0.3, 0.6], amplitude_min: [1, 1, 0.3], amplitude_max: [2, 2, 0.6], max_multiplier: 2}
      asymmetric: {speed: [0.3, 0.6], semi_axis_u: [1, 2], semi_axis_v: [1, 2], asymmetry: [0.1, 0.4], planes: [xz]}
  constraints:
    cutting_static: 0
    path_check: false
    samples_per_period: 32
