# A tiny SAC run for tests of the sweep machinery (seconds, not a policy that flies well):
# 16 x 16 networks, 6 episodes, a checkpoint every 2 episodes (so resuming is exercised).
scenario: ../scenarios/paper_train.yaml
env: ../env/hybrid_extended27.yaml
episodes: 6
checkpoint_every: 2
agent: {algorithm: sac, actor_hidden: [16, 16], critic_hidden: [16, 16], batch_size: 32}
trainer: {seed: 1, replay_capacity: 5000, learning_starts: 100}
exploration: {epsilon_initial: 0.0, epsilon_min: 0.0, noise_sigma0: 0.0}
lr_schedule: {type: constant}
