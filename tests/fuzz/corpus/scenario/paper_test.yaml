# The paper's test environment (§3.1, §4.2): 5 static obstacles and 7 of the 8 dynamic ones,
# drawn per episode with random phases. Start (10,10,5) m, goal (50,50,10) m, 60x60x30 m world.
# Layout (checked by tests/geometry/scenario_layout_test.cpp over a full period of every
# trajectory): pillar_a, block_b and dome_c cut the straight start-goal line; every dynamic
# trajectory passes within 3 m of it; dynamic speeds peak in 0.4-1.5 m/s; start and goal keep
# >= 4 m clearance from every obstacle at all times. Obstacles are independent volumes: a moving
# one may pass through a static one.
name: paper_test
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: pillar_a, shape: cylinder, radius: 3.0, height: 30, position: [21, 22, 15]}
  - {name: block_b, shape: box, size: [7, 5, 14], position: [33, 32, 7], rpy: [0, 0, 30]}
  - {name: dome_c, shape: sphere, radius: 3.0, position: [42, 43, 9]}
  - {name: tower_d, shape: cylinder, radius: 2.5, height: 22, position: [44, 33, 11]}
  - {name: wall_e, shape: box, size: [12, 2, 10], position: [19, 36, 5], rpy: [0, 0, 45]}
dynamic_obstacles:
  - name: circler          # circular motion
    shape: sphere
    radius: 1.5
    trajectory: {type: circular, center: [27, 25, 6.5], radius: 2.5, angular_speed: 0.4}
  - name: spiral           # spiral: circle plus vertical oscillation
    shape: sphere
    radius: 1.2
    trajectory: {type: helix, center: [36.5, 36.5, 9], radius: 2.5, angular_speed: 0.3,
                 vertical_amplitude: 2.0, vertical_cycles: 2}
  - name: weaver           # compound periodic
    shape: sphere
    radius: 1.0
    trajectory: {type: lissajous, center: [15, 19.5, 6], amplitude: [2, 3.5, 1.5],
                 angular_speed: 0.2, multipliers: [1, 2, 1]}
  - name: racetrack        # asymmetric: ellipse with non-uniform angular rate
    shape: sphere
    radius: 1.8
    trajectory: {type: asymmetric, center: [26.5, 30.5, 8.5], semi_axes: [2.0, 3.0],
                 angular_speed: 0.25, asymmetry: 0.5}
  - name: shuttle          # straight line + fluctuation
    shape: sphere
    radius: 1.5
    trajectory: {type: line_wave, start: [32, 43, 8], end: [43, 30, 8], angular_speed: 0.1,
                 wave_amplitude: 1.0, wave_cycles: 3}
  - name: bobber           # vertical oscillation (a short cylinder)
    shape: cylinder
    radius: 1.2
    height: 2.0
    trajectory: {type: vertical, center: [46.5, 45.5, 9.5], amplitude: 3.0, angular_speed: 0.3}
  - name: looper           # vertical loop (circle in the xz plane)
    shape: sphere
    radius: 1.4
    trajectory: {type: circular, center: [38, 37, 10], radius: 3.0, angular_speed: 0.3,
                 plane: xz}
  - name: crosser          # a box sweeping across the line near the start
    shape: box
    size: [2, 2, 2]
    trajectory: {type: line_wave, start: [11, 20, 6], end: [20, 11, 6], angular_speed: 0.12,
                 wave_amplitude: 0.8, wave_cycles: 2}
episode:
  dynamic_count: 7
  random_phase: true
