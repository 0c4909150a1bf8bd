# The safety-penalty measurement of the navigator (docs/training.md, "Choosing the navigator"):
# configs/env/navigator.yaml with safety_penalty -50 instead of -20 below the safety distance;
# everything else equal. Not adopted: it validated lower (best 97.9 % against 99.2 %, seed 1).
profile: hybrid
observation: egocentric     # goal-aligned frame: no absolute position, no bounds size (DESIGN §9)
ray_range: 15.0
dt: 0.1
action_repeat: 5            # the policy acts every 0.5 s; everything else runs every 0.1 s
max_steps: 500
uav_radius: 0.3
safety_distance: 2.0
caution_distance: 3.5
safety_penalty: -50          # the navigator: -20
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
