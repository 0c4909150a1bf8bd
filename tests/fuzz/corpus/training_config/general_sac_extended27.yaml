# The generalist (issue #10): SAC trained on procedural layouts (configs/scenarios/generated_train.yaml,
# a new layout every episode), with the paper's networks, Table 2 hyperparameters and exploration
# (epsilon-greedy 0.5 * 0.995^k, decaying Gaussian noise) and the env of configs/env/general_extended27.yaml:
# hybrid profile, 0.5 s decisions over 0.1 s physics, R2 as a difference, vz in [-0.75, 0.75].
# No demonstrations. Validation: 30 episodes (seeds 500000+i: layouts 50000+ of the training
# stream, which training never flies) every 50 episodes; best_model.ckpt is chosen on them only.
scenario: ../scenarios/generated_train.yaml
env: ../env/general_extended27.yaml
episodes: 600
checkpoint_every: 50
validation_episodes: 30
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
