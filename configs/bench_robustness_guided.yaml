# The robustness point at 1.5x the realistic disturbances (bench_robustness.yaml's all=1.5x row)
# for the navigator and the robust navigator, unguided and with route guidance (issue #32's
# target: >= 90 % success, 0 collisions). uavnav bench --config configs/bench_robustness_guided.yaml --out DIR
scenario: scenarios/missions_test.yaml
episodes: 500
seed: 1000000
supervisor: supervisor.yaml
methods:
  - {name: navigator/sac+supervisor@all=1.5x, checkpoint: ../models/navigator_sac.ckpt, env: env/navigator.yaml, supervisor: true, episodes: 500, disturbances: {position_noise: 0.15, velocity_noise: 0.15, obstacle_position_noise: 0.3, obstacle_velocity_noise: 0.3, ray_noise: 0.15, track_loss: 0.075, latency: 2, response_time: 0.45, command_gain_error: 0.15, wind: 1.125, wind_gust: 0.75, obstacle_speed_scale: 1.375, track_loss_decisions: 3, wind_gust_time: 2.0}}
  - {name: navigator_guided/sac+supervisor@all=1.5x, checkpoint: ../models/navigator_sac.ckpt, env: env/navigator.yaml, supervisor: true, guided: true, episodes: 500, disturbances: {position_noise: 0.15, velocity_noise: 0.15, obstacle_position_noise: 0.3, obstacle_velocity_noise: 0.3, ray_noise: 0.15, track_loss: 0.075, latency: 2, response_time: 0.45, command_gain_error: 0.15, wind: 1.125, wind_gust: 0.75, obstacle_speed_scale: 1.375, track_loss_decisions: 3, wind_gust_time: 2.0}}
  - {name: navigator_robust/sac+supervisor@all=1.5x, checkpoint: ../models/navigator_robust_sac.ckpt, env: env/navigator.yaml, supervisor: true, episodes: 500, disturbances: {position_noise: 0.15, velocity_noise: 0.15, obstacle_position_noise: 0.3, obstacle_velocity_noise: 0.3, ray_noise: 0.15, track_loss: 0.075, latency: 2, response_time: 0.45, command_gain_error: 0.15, wind: 1.125, wind_gust: 0.75, obstacle_speed_scale: 1.375, track_loss_decisions: 3, wind_gust_time: 2.0}}
  - {name: navigator_robust_guided/sac+supervisor@all=1.5x, checkpoint: ../models/navigator_robust_sac.ckpt, env: env/navigator.yaml, supervisor: true, guided: true, episodes: 500, disturbances: {position_noise: 0.15, velocity_noise: 0.15, obstacle_position_noise: 0.3, obstacle_velocity_noise: 0.3, ray_noise: 0.15, track_loss: 0.075, latency: 2, response_time: 0.45, command_gain_error: 0.15, wind: 1.125, wind_gust: 0.75, obstacle_speed_scale: 1.375, track_loss_decisions: 3, wind_gust_time: 2.0}}
