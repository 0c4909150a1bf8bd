# UavNavEnv settings of the navigator (configs/train/navigator_sac.yaml, issue #22): the
# generalist's env (configs/env/general_rays.yaml: hybrid profile, 0.5 s decisions over 0.1 s
# physics, R2 as a potential difference, vz in [-0.75, 0.75] m/s) with the `egocentric`
# observation, which reads no absolute position and no bounds size, so that one policy flies
# any start, goal and area. Baselines in the navigator's bench rows fly this same env.
# Keys are the fields of hybrid::EnvConfig; SI units (m, s, m/s, m/s^2).
profile: hybrid
observation: egocentric_world   # the same entries in the world frame (the frame measurement)
ray_range: 15.0
dt: 0.1
action_repeat: 5            # the policy acts every 0.5 s; everything else runs every 0.1 s
max_steps: 500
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
