# One level of every disturbance (DESIGN §12): what a small multirotor with a depth camera or
# LiDAR tracker, a velocity loop and some wind could meet. Every key, its unit and how it acts:
# docs/disturbances.md. Apply it to any eval or bench method:
#   uavnav eval --checkpoint models/navigator_sac.ckpt --scenario configs/scenarios/missions_test.yaml \
#     --supervisor on --disturbances configs/disturbances/realistic.yaml
position_noise: 0.1            # m, σ on the UAV's own position estimate (per axis)
velocity_noise: 0.1            # m/s, σ on its own velocity estimate
obstacle_position_noise: 0.2   # m, σ on each moving obstacle's position
obstacle_velocity_noise: 0.2   # m/s, σ on each moving obstacle's velocity
ray_noise: 0.1                 # m, σ on each range ray
track_loss: 0.05               # per decision, probability that a moving obstacle's track is lost
track_loss_decisions: 3        # ... for 1..3 decisions
latency: 1                     # physics steps (0.1 s) between the state and its estimate
response_time: 0.3             # s, τ of the velocity loop's first-order response
command_gain_error: 0.1        # the command scaled per axis by a factor in [0.9, 1.1]
wind: 0.75                     # m/s mean wind, horizontal, direction drawn per episode
wind_gust: 0.5                 # m/s, σ of the gusts per axis
wind_gust_time: 2.0            # s, the gusts' correlation time
obstacle_speed_scale: 1.25     # moving obstacles 25 % faster than the scenario says
