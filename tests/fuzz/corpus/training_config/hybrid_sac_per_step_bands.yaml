# The experiment behind README "Training", change 1: configs/train/hybrid_sac.yaml with R2's
# approach bands paid every step (the paper's Eq. (9)) and the demonstrations left to age out of
# the replay buffer (no keep_warmup), 1200 episodes. Measured here: training success 14 % over
# the last 50 episodes, at most 8/30 validation successes (27 %), and 500-step timeouts with
# returns near 1750 -- the policy circles the goal at 1 m < d < 2 m (train_log.csv, validation.csv).
scenario: ../../scenarios/paper_train.yaml
env: ../../env/hybrid_extended27_per_step.yaml
episodes: 1200
checkpoint_every: 50
validation_episodes: 30
warmup_controller: rrtstar_tracker
agent:
  algorithm: sac
  target_entropy_per_dim: -3.0
trainer:
  seed: 1
  learning_starts: 20000
exploration:
  epsilon_initial: 0.0
  epsilon_min: 0.0
  noise_sigma0: 0.0
lr_schedule:
  type: constant
