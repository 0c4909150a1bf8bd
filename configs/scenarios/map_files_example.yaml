# Maps from files (docs/map_files.md): a small OctoMap of a campus (configs/maps/campus.bt: four
# buildings as a scan sees them, walls and roofs of 1 m voxels, written with the octomap API)
# turned 25° about z, and a triangle mesh (configs/maps/bridge.obj: two towers joined by a deck,
# and a pyramid) turned -15° and scaled by 1.2, beside one primitive and two moving spheres.
# Relative map file names are read from this file's folder.
#   uavnav scene --scenario configs/scenarios/map_files_example.yaml
#   uavnav eval --controller rrtstar_tracker --supervisor on --episodes 6 \
#     --env configs/env/navigator.yaml --scenario configs/scenarios/map_files_example.yaml
#   uavnav eval --checkpoint models/navigator_sac.ckpt --supervisor on --episodes 6 \
#     --scenario configs/scenarios/map_files_example.yaml
# (both 6/6 successes, no collision; a 92 m mission needs the navigator env's 250 s budget).
name: map_files_example
bounds: {min: [0, 0, 0], max: [100, 60, 30]}
min_altitude: 0.5
start: [4, 30, 6]
goal: [96, 28, 8]
static_obstacles:
  - {name: mast, shape: cylinder, radius: 1.0, height: 20, position: [55, 22, 10]}
maps:
  - {file: ../maps/campus.bt, name: campus, position: [30, 30, 0], yaw: 25}
  - {file: ../maps/bridge.obj, name: bridge, position: [76, 30, 0], yaw: -15, scale: 1.2}
dynamic_obstacles:
  - name: crosser
    shape: sphere
    radius: 1.2
    trajectory: {type: line_wave, start: [55, 10, 7], end: [55, 50, 7], angular_speed: 0.05,
                 wave_amplitude: 1.0}
  - name: circler
    shape: sphere
    radius: 1.0
    trajectory: {type: circular, center: [88, 29, 7], radius: 3, angular_speed: 0.3}
episode:
  random_phase: true
