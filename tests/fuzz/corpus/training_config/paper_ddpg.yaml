# DDPG on the paper profile, the paper's setting (§3.2, §4.1, Table 2): 2000 episodes on
# paper_train (5 static + 5 of 8 dynamic obstacles per episode), 2x256 networks, batch 128,
# replay 100 000, gamma 0.99, tau 0.005.
# Exploration: epsilon_k = max(0.01, 0.5 * 0.995^k) uniform random actions, else the policy's
# action plus Gaussian noise decaying the same way; LR: lr_k = lr0 * max(0.1, 0.999^k).
scenario: ../scenarios/paper_train.yaml
env: ../env/paper.yaml
episodes: 2000
checkpoint_every: 100
# Not in the paper: 20 deterministic validation episodes (seeds 500000+) at every checkpoint;
# best_model.ckpt keeps the best (uavnav bench uses it, see models/README.md).
validation_episodes: 20
agent:
  algorithm: ddpg
  actor_hidden: [256, 256]
  critic_hidden: [256, 256]
  actor_lr: 3.0e-4
  critic_lr: 3.0e-4
  alpha_lr: 3.0e-4
  gamma: 0.99
  tau: 0.005
  batch_size: 128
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
