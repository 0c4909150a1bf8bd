# A tiny sweep for tests and a first look (about a minute with --local 2): configs/train/tiny_sac
# x 5 seeds, each model on 20 test episodes in 2 shards, merged with bootstrap intervals.
#   build/apps/uavnav sweep --config configs/sweeps/tiny.yaml --out runs/sweep_tiny --local 2
name: uavnav-tiny
train:
  configs: [../train/tiny_sac.yaml]
  seeds: [1, 2, 3, 4, 5]
  model: model.ckpt
eval:
  scenario: ../scenarios/paper_test.yaml
  episodes: 20
  seed: 1000000
  shards: 2
slurm:
  train: {cpus_per_task: 1, time: "00:10:00", max_parallel: 2}
  eval: {cpus_per_task: 1, time: "00:10:00", max_parallel: 2}
  merge: {cpus_per_task: 1, time: "00:05:00"}
