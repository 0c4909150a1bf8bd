# The safety-penalty measurement of the navigator (docs/training.md, "Choosing the navigator"):
# configs/train/navigator_sac.yaml in configs/env/navigator_safety50.yaml (safety_penalty -50
# instead of -20); everything else equal. Seed 1 was run from an equal copy (absolute paths).
name: navigator_sac_safety50
scenario: ../../scenarios/missions_train.yaml
env: ../../env/navigator_safety50.yaml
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
