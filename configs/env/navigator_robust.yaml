# The robust navigator's training env (configs/train/navigator_robust.yaml, issue #24): the
# navigator's env (configs/env/navigator.yaml) with domain randomization: every episode draws
# each disturbance uniformly from its range below (0 up to about twice the level of
# configs/disturbances/realistic.yaml; the mean wind up to 1 m/s, below the 1.5 m/s the UAV can
# fly against). Evaluation flies the perfect simulator unless a disturbances file is given
# (--disturbances): checkpoints do not carry this block. Keys: hybrid::EnvConfig fields;
# the block's keys and units: docs/disturbances.md.
profile: hybrid
observation: egocentric     # as the navigator (configs/env/navigator.yaml)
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
disturbances:
  position_noise: [0, 0.2]           # m
  velocity_noise: [0, 0.2]           # m/s
  obstacle_position_noise: [0, 0.4]  # m
  obstacle_velocity_noise: [0, 0.4]  # m/s
  ray_noise: [0, 0.2]                # m
  track_loss: [0, 0.1]               # per decision
  track_loss_decisions: 3
  latency: [0, 2]                    # physics steps (whole numbers)
  response_time: [0, 0.6]            # s
  command_gain_error: [0, 0.2]
  wind: [0, 1.0]                     # m/s mean
  wind_gust: [0, 0.75]               # m/s
  wind_gust_time: 2.0                # s
  obstacle_speed_scale: [1, 1.5]
