# The browser test's bench: three baselines (no checkpoints needed) on the first 2 test episodes,
# recorded into <out>/recordings/bench.json. Paths are relative to this file.
scenario: ../../configs/scenarios/paper_test.yaml
episodes: 2
seed: 1000000
supervisor: ../../configs/supervisor.yaml
methods:
  - {name: hybrid/straight+supervisor, controller: straight, env: ../../configs/env/hybrid.yaml, supervisor: true}
  - {name: hybrid/potential_field, controller: potential_field, env: ../../configs/env/hybrid.yaml}
  - {name: hybrid/straight, controller: straight, env: ../../configs/env/hybrid.yaml}
