# The navigator (issue #22, DESIGN §9 "Missions and areas"): SAC trained on missions and areas
# of every kind (configs/scenarios/missions_train.yaml: a new area, mission and layout every 10
# episodes, obstacle counts per 100 m of mission) with the `egocentric` observation
# (configs/env/navigator.yaml: goal-aligned frame, no absolute position, no bounds size), the
# paper's networks, Table 2 hyperparameters and exploration, no demonstrations. Validation: 1000
# episodes (seeds 500000+i: 100 layouts 50000+ of the training stream, which training never
# flies) every 50 episodes; best_model.ckpt is chosen on them only. 1000, not 30: validation
# success moves by 2-5 points between checkpoints 50 episodes apart and 30 episodes cannot tell
# 96 % from 99 % (docs/training.md, "Choosing the navigator"); 1000 cost about 3 s a time.
name: navigator_sac
scenario: ../scenarios/missions_train.yaml
env: ../env/navigator.yaml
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
