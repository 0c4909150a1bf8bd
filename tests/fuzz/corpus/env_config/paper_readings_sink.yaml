# Paper profile, reading: the z action as thrust against a constant sink, vz in [-0.75, 0.75] m/s
# (configs/env/paper.yaml with only the lines marked 'reading' changed; issue #11, README "The paper's protocol")
profile: paper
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
goal_reward: per_step       # Eq. (9) every step (per_step | difference)
hover_window: 20            # R4 when within hover_displacement of each of the last 20 positions
hover_displacement: 0.1
hover_penalty: -10
sensing_range: 10.0
max_horizontal_speed: 1.5   # vx, vy = 1.5 a
min_vertical_speed: -0.75   # reading: thrust against a constant sink, vz = 0.75 a_z
max_vertical_speed: 0.75    # reading
max_accel: 4.0
emergency_speed: 2.5        # supervisor maneuvers ("thrust reinforcement")
emergency_accel: 8.0
