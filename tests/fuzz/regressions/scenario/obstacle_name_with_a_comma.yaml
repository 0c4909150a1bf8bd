# Found by fuzzing: an obstacle name holding ", " and parentheses loaded, but the scenario's
# export wrote it unquoted into a flow map, so the export did not load back.
name: "named, oddly"
start: [10, 10, 5]
goal: [50, 50, 10]
static_obstacles:
  - {name: "pillar, west (tall)", shape: cylinder, radius: 2, height: 20, position: [30, 20, 10]}
  - {name: "say \"hi\"\t", shape: sphere, radius: 1, position: [20, 40, 5]}
  - {name: "null", shape: sphere, radius: 1, position: [40, 20, 5]}
dynamic_obstacles:
  - {name: "loop: xz", shape: sphere, radius: 1.4,
     trajectory: {type: circular, center: [38, 37, 10], radius: 3, angular_speed: 0.3, plane: xz}}
