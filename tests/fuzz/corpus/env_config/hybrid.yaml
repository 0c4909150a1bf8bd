# UavNavEnv settings, hybrid profile (DESIGN §3): the 2 m safety distance is a soft boundary
# (-20 per step, a safety violation); contact (clearance <= 0) ends the episode as a collision.
# Keys are the fields of hybrid::EnvConfig; SI units (m, s, m/s, m/s^2).
profile: hybrid
observation: paper15        # paper15 | extended27
dt: 0.1
max_steps: 500
uav_radius: 0.3
safety_distance: 2.0
caution_distance: 3.5       # R3 = -2/c for safety_distance <= c < caution_distance
safety_penalty: -20
contact_penalty: -200
success_radius: 1.0
success_bonus: 200
# R2's approach bands as a potential difference, not every step (the paper): with per_step,
# SAC learned to circle the goal at 1 m < d < 2 m, collecting up to 40 per step without ending
# the episode (README "Training"). Potential-based shaping keeps the optimal policy.
goal_reward: difference     # per_step | difference
hover_window: 20            # R4 when within hover_displacement of each of the last 20 positions
hover_displacement: 0.1
hover_penalty: -10
sensing_range: 10.0
max_horizontal_speed: 1.5   # vx, vy = 1.5 a
min_vertical_speed: 0.0     # vz = 0.75 (a_z + 1) in [0, 1.5]: no descent
max_vertical_speed: 1.5
max_accel: 4.0
emergency_speed: 2.5        # supervisor maneuvers ("thrust reinforcement")
emergency_accel: 8.0
