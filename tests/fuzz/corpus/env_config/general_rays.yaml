# UavNavEnv settings of the generalist with the rays observation (configs/train/general_sac.yaml, issue #10): the
# profile (clearance < 2 m a safety violation, contact a collision; the supervisor acts at 1.6 m)
# with the env reading that made the paper's own protocol learn on every seed (README "The
# paper's protocol"): 0.5 s decisions over the 0.1 s physics step, R2's bands as a potential
# difference, and the z action as thrust against a constant sink (vz in [-0.75, 0.75] m/s).
# Keys are the fields of hybrid::EnvConfig; SI units (m, s, m/s, m/s^2).
profile: hybrid
observation: rays           # extended27 over the 3 nearest moving obstacles + 34 rays of the static obstacles and walls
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
