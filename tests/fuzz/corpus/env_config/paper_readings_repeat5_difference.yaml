# Paper profile, reading: 0.5 s decisions over the 0.1 s physics step and R2 as a potential difference
# (configs/env/paper.yaml with only the lines marked 'reading' changed; issue #11, README "The paper's protocol")
profile: paper
observation: paper15        # paper15 | extended27
dt: 0.1
action_repeat: 5            # reading: the policy acts every 0.5 s, checked every 0.1 s
max_steps: 500
uav_radius: 0.3
safety_distance: 2.0
caution_distance: 3.5       # R3 = -2/c for safety_distance <= c < caution_distance
safety_penalty: -20
contact_penalty: -200
success_radius: 1.0
success_bonus: 200
goal_reward: difference     # reading: Phi(d) - Phi(d_prev)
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
