# Our SAC protocol (configs/train/hybrid_sac.yaml) over 5 training seeds, each best model on the
# 2000 test episodes with and without the supervisor, in 4 evaluation shards.
#   build/apps/uavnav sweep --config configs/sweeps/hybrid_sac_5seeds.yaml --out runs/sweep_sac --slurm
# One training run took 779 s on 2 cores (README "Training"); the evaluation of 10 models x 2000
# episodes is a few minutes of one core.
name: uavnav-hybrid-sac
train:
  configs: [../train/hybrid_sac.yaml]
  seeds: [1, 2, 3, 4, 5]
  model: best_model.ckpt
eval:
  scenario: ../scenarios/paper_test.yaml
  episodes: 2000
  seed: 1000000
  shards: 4
  env: ../env/hybrid.yaml          # the bench's env; each checkpoint's profile/observation apply
  supervisor: ../supervisor.yaml
  with_supervisor: true
slurm:
  train: {cpus_per_task: 2, time: "01:00:00", mem: 4G, max_parallel: 5}
  eval: {cpus_per_task: 2, time: "00:30:00", mem: 2G, max_parallel: 4}
  merge: {cpus_per_task: 1, time: "00:10:00", mem: 1G}
