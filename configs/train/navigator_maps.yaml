# The navigator that flies maps and traffic (issue #32, item 3; DESIGN §14): the navigator
# (models/navigator_sac.ckpt, configs/train/navigator_sac.yaml) trained further, guided, on a
# mixture of the whole-area maps, the dense traffic and the missions it was trained on:
#  - scenarios: each training episode flies maps_train (weight 2), traffic_train (1) or
#    missions_train (1), drawn from its seed (configs/scenarios/*_train.yaml; the test streams
#    are other layout seeds);
#  - guided: in training and validation the policy observes the look-ahead point of a route on
#    the static map as its goal (hybrid::GuidedEnv, the GuidedController that flies it in
#    `uavnav eval --guided` and bench `guided: true`), so training and flight observations match;
#  - init_checkpoint: it starts from the shipped navigator's networks (fine-tuning, with a
#    tenth of the paper's exploration: it already flies);
#  - the env is the navigator's (configs/env/navigator.yaml), rewards unchanged.
# Selection rule, fixed before any test episode was flown: validation every 50 episodes on
# 100 maps_train + 50 traffic_train + 50 missions_train episodes (seeds 500000+i of each
# stream, guided, no supervisor); best_model.ckpt is the validation of the highest
# success rate − collision rate − 0.25 · safety-violation rate (pooled over the 200), ties by
# success, collisions, return (validation_violation_weight: one point of success is worth four
# points of episodes within 2 m). 200, not more: a guided validation episode plans its route
# (≈ 0.2 s of CPU), and 350 every 50 episodes cost 5 min a time on the shared machine.
name: navigator_maps_sac
scenarios:
  - {scenario: ../scenarios/maps_train.yaml, weight: 2, validation_episodes: 100}
  - {scenario: ../scenarios/traffic_train.yaml, weight: 1, validation_episodes: 50}
  - {scenario: ../scenarios/missions_train.yaml, weight: 1, validation_episodes: 50}
guided: true
init_checkpoint: ../../models/navigator_sac.ckpt
env: ../env/navigator.yaml
episodes: 400
checkpoint_every: 50
validation_violation_weight: 0.25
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
  epsilon_initial: 0.05
  epsilon_min: 0.01
  epsilon_decay: 0.995
  noise_sigma0: 0.1
  noise_decay: 0.995
lr_schedule:
  type: exponential
  decay: 0.999
  floor: 0.1
