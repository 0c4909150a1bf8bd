# The held-out dense-traffic suite (issue #32, DESIGN §14): every method on the same 2000 test
# episodes of configs/scenarios/traffic_test.yaml (each episode its own layout: a mission
# anywhere in its area, 40-150 m, crossed by 20-40 moving obstacles per 100 m of it at up to
# 2.5 m/s - crossing and head-on flows, circling traffic, groups that move together - beside a
# few static obstacles), a stream no training run flies; episode i seeded 1000000 + i; path /
# reference uses each layout's own RRT* reference in the method's envelope; episodes.csv
# carries each episode's difficulty (scripts/plot_results --by-difficulty).
# Like for like: the navigator and the navigator_env/* baselines fly the same env
# (configs/env/navigator.yaml); the classic baselines appear with the supervisor too.
scenario: scenarios/traffic_test.yaml
episodes: 2000
seed: 1000000
supervisor: supervisor.yaml
methods:
  - {name: navigator/sac+supervisor, checkpoint: "../models/seeds/navigator_sac_seed{seed}.policy", seeds: [1], env: env/navigator.yaml, supervisor: true}
  - {name: navigator_env/rrtstar_tracker+supervisor, controller: rrtstar_tracker, env: env/navigator.yaml, supervisor: true}
  - {name: navigator_env/potential_field+supervisor, controller: potential_field, env: env/navigator.yaml, supervisor: true}
