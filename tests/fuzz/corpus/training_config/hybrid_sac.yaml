# SAC on the hybrid profile: the paper's networks and hyperparameters (Table 2: 2x256, batch 128,
# replay 100 000, gamma 0.99, tau 0.005, alpha from 0.2, Adam 3e-4) with four measured changes
# (README "Training"), on paper_train (5 static + 5 of 8 dynamic obstacles per episode):
#  1. env hybrid_extended27: the UAV sees the goal vector and obstacle motion, and R2's approach
#     bands are paid as a potential difference (goal_reward: difference) -- with the paper's
#     per-step bands SAC learned to circle the goal instead of reaching it;
#  2. the first 20 000 steps (~45 episodes) are flown by the RRT* tracker baseline and kept in
#     the replay buffer for the whole run (keep_warmup), so successes are never forgotten;
#  3. no epsilon-greedy or added Gaussian noise: uniform random actions climb at 0.75 m/s on
#     average, and the action space cannot descend, so they ruin episodes irreversibly; SAC
#     explores with its own policy, whose target entropy is -3 per dimension (paper: -1);
#  4. constant learning rates.
scenario: ../scenarios/paper_train.yaml
env: ../env/hybrid_extended27.yaml
episodes: 1000
checkpoint_every: 50
# 30 deterministic validation episodes (seeds 500000+) at every checkpoint; best_model.ckpt keeps
# the best, which models/hybrid_sac.ckpt is (models/README.md).
validation_episodes: 30
warmup_controller: rrtstar_tracker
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
  target_entropy_per_dim: -3.0
trainer:
  seed: 1
  replay_capacity: 100000
  learning_starts: 20000
  keep_warmup: true
  updates_per_step: 1
exploration:
  epsilon_initial: 0.0
  epsilon_min: 0.0
  noise_sigma0: 0.0
lr_schedule:
  type: constant
