name: s
train:
  configs: [a.yaml]
  seeds: [1]
  model: model.ckpt
eval:
  scenario: s.yaml
  episodes: 2
slurm:
  [train]: {time: "00:10:00"}
