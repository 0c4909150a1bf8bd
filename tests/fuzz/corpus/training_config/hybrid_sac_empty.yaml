# Sanity check: hybrid_sac.yaml (the paper's settings) on the obstacle-free scene, 100 episodes.
# Evaluate with: uavnav eval --checkpoint OUT/model.ckpt --scenario configs/scenarios/empty.yaml
scenario: ../scenarios/empty.yaml
env: ../env/hybrid_extended27.yaml   # the UAV sees obstacle motion (paper15 cannot)
episodes: 100
checkpoint_every: 100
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
