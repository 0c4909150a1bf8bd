# The navigator's env (configs/env/navigator.yaml, the same settings key for key) with a time
# budget that follows the mission (issue #33, DESIGN §15): max(500, ⌈2 · T / 0.5 s⌉) decisions, T
# the straight line's least time at 1.5 m/s horizontal and 0.75 m/s vertical — twice the
# fastest flight of the line, so a 1 km mission has 1333 s instead of the fixed 250 s. For the
# large_* suites (configs/bench_large.yaml); below ~190 m it is navigator.yaml's 500 decisions.
profile: hybrid
observation: egocentric     # goal-aligned frame: no absolute position, no bounds size (DESIGN §9)
ray_range: 15.0
dt: 0.1
action_repeat: 5            # the policy acts every 0.5 s; everything else runs every 0.1 s
max_steps: 500
time_budget_factor: 2.0   # decisions follow the mission (EnvConfig::time_budget_factor)
uav_radius: 0.3
safety_distance: 2.0
caution_distance: 3.5
safety_penalty: -20
contact_penalty: -200
success_radius: 1.0
success_bonus: 200
goal_reward: difference
hover_window: 20
hover_displacement: 0.1
hover_penalty: -10
sensing_range: 10.0
max_horizontal_speed: 1.5
min_vertical_speed: -0.75   # vz = 0.75 a_z: the UAV can come down to the goal
max_vertical_speed: 0.75
max_accel: 4.0
emergency_speed: 2.5
emergency_accel: 8.0
