# Found by fuzzing: yaml-cpp keeps one of two equal keys without a word; refused now.
scenario: scenarios/paper_test.yaml
episodes: 20
episodes: 2000
methods:
  - {name: a, controller: straight, env: env/hybrid.yaml}
