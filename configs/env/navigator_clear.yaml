# Clearance shaping for the map navigator (configs/train/navigator_maps_clear.yaml, issue #32):
# configs/env/navigator.yaml with the caution band R3 = -2/c widened from [2, 3.5) to [2, 5) m,
# so that the policy pays for every decision it spends within 5 m of an obstacle (-1 at 2 m,
# -0.4 at 5 m; progress pays at most 0.75 a decision); everything else equal. Rewards only:
# the flight (limits, decision interval, observation) is the navigator's.
profile: hybrid
observation: egocentric     # goal-aligned frame: no absolute position, no bounds size (DESIGN §9)
ray_range: 15.0
dt: 0.1
action_repeat: 5            # the policy acts every 0.5 s; everything else runs every 0.1 s
max_steps: 500
uav_radius: 0.3
safety_distance: 2.0
caution_distance: 5.0          # the navigator: 3.5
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
