# The browser test's bench: four baselines (no checkpoints needed; one flies a mission of its
# own) on the first 2 test episodes, recorded into <out>/recordings/bench.json. Paths are
# relative to this file.
scenario: ../../configs/scenarios/paper_test.yaml
episodes: 2
seed: 1000000
supervisor: ../../configs/supervisor.yaml
methods:
  - {name: hybrid/straight+supervisor, controller: straight, env: ../../configs/env/hybrid.yaml, supervisor: true}
  - {name: hybrid/potential_field, controller: potential_field, env: ../../configs/env/hybrid.yaml}
  - {name: hybrid/straight, controller: straight, env: ../../configs/env/hybrid.yaml}
  # A mission of its own (the viewer draws its scene, version 2 of the recording).
  - {name: hybrid/straight_reversed, controller: straight, env: ../../configs/env/hybrid.yaml,
     start: [50, 10, 5], goal: [10, 50, 10]}
