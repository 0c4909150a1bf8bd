# Issue #11 ablation: configs/train/paper_td3.yaml (the paper's protocol, Table 2) with the env
# reading 'repeat5_difference_sink' (configs/env/paper_readings/repeat5_difference_sink.yaml). 800 episodes instead of 2000 (CPU budget:
# epsilon reaches its floor 0.01 at episode ~780), validation every 50 episodes.
scenario: ../../scenarios/paper_train.yaml
env: ../../env/paper_readings/repeat5_difference_sink.yaml
episodes: 800
checkpoint_every: 50
validation_episodes: 20
agent:
  algorithm: td3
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
