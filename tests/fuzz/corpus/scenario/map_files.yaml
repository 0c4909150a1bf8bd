name: map_files
bounds: {min: [0, 0, 0], max: [60, 60, 30]}
start: [5, 5, 5]
goal: [55, 55, 5]
static_obstacles:
  - {name: post, shape: box, size: [1, 1, 10], position: [30, 30, 5]}
maps:
  - {file: campus.bt, name: campus, position: [30, 30, 0], yaw: 25, scale: [1, 2, 1.5], occupancy_threshold: 0.6, max_boxes_per_chunk: 16}
  - {file: bridge.obj, rpy: [0, 5, -15], scale: 1.2, max_triangles_per_chunk: 8}
