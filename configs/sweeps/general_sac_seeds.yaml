# The generalist (configs/train/general_sac.yaml, procedural layouts only) over training seeds
# 2-5; seed 1 is the shipped models/general_sac.ckpt (the config's own seed). Each best model on
# the 2000 held-out generated_test episodes with and without the supervisor, in 2 shards.
#   build/apps/uavnav sweep --config configs/sweeps/general_sac_seeds.yaml --out runs/sweep_general --local 1
name: uavnav-general-sac
train:
  configs: [../train/general_sac.yaml]
  seeds: [2, 3, 4, 5]
  model: best_model.ckpt
eval:
  scenario: ../scenarios/generated_test.yaml
  episodes: 2000
  seed: 1000000
  shards: 2
  supervisor: ../supervisor.yaml
  with_supervisor: true
slurm:
  train: {cpus_per_task: 1, time: "01:00:00", mem: 4G, max_parallel: 4}
  eval: {cpus_per_task: 2, time: "00:30:00", mem: 2G, max_parallel: 2}
  merge: {cpus_per_task: 1, time: "00:10:00", mem: 1G}
