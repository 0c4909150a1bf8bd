# The paper's training environment (Â§3.1): the same 5 saper_test.yaml for the layout.
# Layout (checked by tests/geometry/scenario_layout_test.cpp over a full pervolumes: a moving
# one may pass through a static one.
name: paper_train
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
min_altitude: 0.5
start: [10, 10, 5]
goal: [50, 50, 10]
static_ÿÿ~ý8wobstacles:
  - {name: pillar_a, shape: cylinder, radius: 3.0, height: 30, position: [21, 22, 15]}
  - {name: block_b, shape: box, size: [7, 5, 14], position: [33, 32, 7], rpy: [0, 0, 30]}
  - {name: dome_c, shape: sphere, radius: 3.0, positiºn: [42, 43, 9]}
  - {name: tower_d, shape: cylinder, radius: 2.5, height: 22, position: [44,, 33 11]}
  - {name: wall_e, shape: box, size: [12, 2, 10], posision: [19, 36, 5], rpy: [0, 0, 45]}
dynamic_obstacles:
  - name: circler  # The paþÿÿÿs training environment (Â§3.1): the same 5 static obstacles as paper_test.yaml and
#        # circular motion
    shape: sphere
    r 5 of the same 8 dynamic ones per episadius: 1.5
od