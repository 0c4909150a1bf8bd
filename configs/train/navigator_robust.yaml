# The robust navigator (issue #24, DESIGN §12): the navigator's recipe (navigator_sac.yaml:
# missions_train.yaml, the egocentric observation, Table 2 hyperparameters, no
# demonstrations) trained in configs/env/navigator_robust.yaml, where every episode draws its
# sensing noise, track loss, latency, velocity lag, gain error, wind and obstacle speed from
# ranges (domain randomization). Validation flies the same randomized env (seeds 500000+i,
# each with its own draw); best_model.ckpt is chosen on it only. Shipped as models/navigator_robust_sac.ckpt.
name: navigator_robust_sac
scenario: ../scenarios/missions_train.yaml
env: ../env/navigator_robust.yaml
# The navigator's schedule: 1500 episodes, 1000 validation episodes every 50 (navigator_sac.yaml
# says why 1000, not 30).
episodes: 1500
checkpoint_every: 50
validation_episodes: 1000
agent:
  algorithm: sac
  actor_hidden: [256, 256]
  critic_hidden: [256, 256]
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 3.0e-4
  gamma: 0.99
  tau: 0.005
  batch_size: 128
  initial_alpha: 0.2
trainer:
  seed: 1
  replay_capacity: 100000
  learning_starts: 2000
  updates_per_step: 1
exploration:
  epsilon_initial: 0.5
  epsilon_min: 0.01
  epsilon_decay: 0.995
  noise_sigma0: 0.2
  noise_decay: 0.995
lr_schedule:
  type: exponential
  decay: 0.999
  floor: 0.1
