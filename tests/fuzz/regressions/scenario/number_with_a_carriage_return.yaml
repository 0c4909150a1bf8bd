# The paper's training environment (Â§3.1): the same 5 static obstacles as paper_test.yaml and
# 5 of the same 8 dynamic ones per episode, with random phases. See paper_test.yaml for the layout.
# Layout (checked by tests/geometry/scenario_layout_test.cpp over a full period of every
# trajectory): pillar_a, block_b and dome_c cut the straight start-goal line; every dynamic
# trajectory passes within 3 m of it; dynamic speeds peak in 0.4-1.5 m/s; start and goal keep
# >= 4 m clearance from every obstacle at all times. Obstacles are independent volumes: a moving
# one may pass through a static one.
name: paper_train
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: pillar_a, shape: cylinder, radius: 3.0, height: 30, position: [21, 22, 15]}
  - {name: block_b, shape:_wave, start: [11, 20, 6], end: [20, 11, 6], angular_speœ›ÅßÏÑÎÍ,
                 wave_amplitude: 0.8, wave_cycles: 2}
episode:
  dynamic_count: 5
  random_phase: true
