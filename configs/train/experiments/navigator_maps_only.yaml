# Lever 1 of issue #32 item 3, measured alone: the navigator's recipe (configs/train/navigator_sac.yaml)
# trained on the whole-area maps (configs/scenarios/maps_train.yaml) instead of missions_train.
# Validation: 300 episodes of the maps_train stream (seeds 500000+i) every 50 episodes.
name: navigator_maps_only
scenario: ../../scenarios/maps_train.yaml
env: ../../env/navigator.yaml
episodes: 1500
checkpoint_every: 50
validation_episodes: 300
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
